// PhaseClock: where a command's time goes, for --verbose. Each phase that ends is one line on
// stderr ("time  scene load  12.3 ms"), then the total; quiet, it only keeps time.
#pragma once

#include <chrono>
#include <string_view>

namespace pipediff {

class PhaseClock {
 public:
  explicit PhaseClock(bool verbose);

  bool verbose() const { return verbose_; }
  // Ends the phase begun at the last lap (or at construction) and names it; the next begins.
  void lap(std::string_view phase);
  // A phase timed elsewhere (on another thread), printed as a lap is; the clock runs on.
  void note(std::string_view phase, double ms) const;
  // Milliseconds since construction, and a line that says so when verbose.
  double total(std::string_view what = "total") const;

 private:
  using Clock = std::chrono::steady_clock;
  bool verbose_;
  Clock::time_point start_, last_;
};

}  // namespace pipediff
