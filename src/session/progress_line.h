// A progress line on a terminal for work that runs longer than about two seconds: what is being
// done and for how long, redrawn each second on stderr and cleared when the work ends. Nothing
// when stderr is not a terminal or under --quiet, so logs and scripts see no carriage returns.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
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

  // What is being done now ("drawing A through cpu-ray"); clears the step.
  void phase(std::string what);
  // How far within the phase, from any thread: a step ("tracing") and its fraction done, 0 to 1,
  // or negative when not known. A renderer's RenderProgress (pipeline/renderer.h) calls it.
  void step(std::string_view step, double fraction);
  // The work is done: the line is cleared (before the command prints its results).
  void finish();

 private:
  void run();
  // With mutex_ held: whether the line is drawn by now, and drawing it.
  bool due() const;
  void draw();

  std::string command_, what_, step_;
  double fraction_ = -1.0;
  std::chrono::steady_clock::time_point started_;
  std::chrono::milliseconds after_{2000};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool active_ = false;  // set once, before the thread starts: a line may be drawn
  bool done_ = false, shown_ = false;
  std::thread thread_;
};

}  // namespace pipediff
