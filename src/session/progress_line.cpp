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
}

void ProgressLine::run() {
  std::unique_lock lock(mutex_);
  auto next = started_ + after_;
  while (!wake_.wait_until(lock, next, [this] { return done_; })) {
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(
                             std::chrono::steady_clock::now() - started_)
                             .count();
    std::fprintf(stderr, "\r%s: %s (%llds)\033[K", command_.c_str(), printable(what_).c_str(),
                 (long long)seconds);
    std::fflush(stderr);
    shown_ = true;
    set_progress_line_shown(true);
    next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  }
  if (shown_) {
    set_progress_line_shown(false);
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
}

}  // namespace pipediff
