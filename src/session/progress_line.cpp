// The progress line's thread: it sleeps until the work has run `after_`, then redraws the line
// each second until the work ends.
#include "session/progress_line.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "base/error.h"
#include "base/warnings.h"

namespace pipediff {

ProgressLine::ProgressLine(std::string command)
    : command_(std::move(command)), started_(std::chrono::steady_clock::now()) {
  if (quiet() || !isatty(fileno(stderr))) return;
  if (const char* after = std::getenv("PIPEDIFF_PROGRESS_AFTER_MS")) {
    after_ = std::chrono::milliseconds(std::atoi(after));
  }
  active_ = true;
  thread_ = std::thread([this] { run(); });
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::finish() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ProgressLine::phase(std::string what) {
  std::lock_guard lock(mutex_);
  what_ = std::move(what);
  step_.clear();
  fraction_ = -1.0;
  if (due()) draw();
}

void ProgressLine::step(std::string_view step, double fraction) {
  if (!active_) return;  // no line to draw: not a terminal, or --quiet
  std::lock_guard lock(mutex_);
  fraction_ = fraction;
  if (step_ == step) return;  // the fraction is drawn with the next second's line
  step_ = step;
  if (due()) draw();
}

bool ProgressLine::due() const {
  return active_ && !done_ && std::chrono::steady_clock::now() >= started_ + after_;
}

void ProgressLine::draw() {
  const auto seconds =
      std::chrono::duration_cast<std::chrono::seconds>(std::chrono::steady_clock::now() - started_)
          .count();
  std::string what = what_;
  if (!step_.empty()) what += ": " + step_;
  if (fraction_ >= 0.0) what += " " + std::to_string(int(fraction_ * 100.0)) + "%";
  std::fprintf(stderr, "\r%s: %s (%llds)\033[K", command_.c_str(), printable(what).c_str(),
               (long long)seconds);
  std::fflush(stderr);
  shown_ = true;
  set_progress_line_shown(true);
}

void ProgressLine::run() {
  std::unique_lock lock(mutex_);
  auto next = started_ + after_;
  // Redrawn each second; a new phase or step is drawn at once by the thread that sets it.
  while (!wake_.wait_until(lock, next, [this] { return done_; })) {
    draw();
    next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  }
  if (shown_) {
    set_progress_line_shown(false);
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
}

}  // namespace pipediff
