// The phase lines of --verbose.
#include "session/phase_clock.h"

#include <cstdio>
#include <string>

namespace pipediff {

PhaseClock::PhaseClock(bool verbose) : verbose_(verbose), start_(Clock::now()), last_(start_) {}

void PhaseClock::lap(std::string_view phase) {
  const Clock::time_point now = Clock::now();
  note(phase, std::chrono::duration<double, std::milli>(now - last_).count());
  last_ = now;
}

void PhaseClock::note(std::string_view phase, double ms) const {
  if (verbose_) std::fprintf(stderr, "time  %-36s %8.1f ms\n", std::string(phase).c_str(), ms);
}

double PhaseClock::total(std::string_view what) const {
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  note(what, ms);
  return ms;
}

}  // namespace pipediff
