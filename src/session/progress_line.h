// A progress line on a terminal for work that runs longer than about two seconds: what is being
// done and for how long, redrawn each second on stderr and cleared when the work ends. Nothing
// when stderr is not a terminal or under --quiet, so logs and scripts see no carriage returns.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace pipediff {

class ProgressLine {
 public:
  // `command`: the line's first word ("render"). $PIPEDIFF_PROGRESS_AFTER_MS, when set, replaces
  // the two seconds (the tests' hook: 0 draws the line at once).
  explicit ProgressLine(std::string command);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // What is being done now ("drawing A through cpu-ray").
  void phase(std::string what);
  // The work is done: the line is cleared (before the command prints its results).
  void finish();

 private:
  void run();

  std::string command_, what_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::milliseconds after_{2000};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false, shown_ = false;
  std::thread thread_;
};

}  // namespace pipediff
