// The warning sink behind warn(): stderr unless a sink is installed.
#include "base/warnings.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace pipediff {
namespace {

std::mutex sink_mutex;
std::function<void(const std::string&)> current_sink;
std::atomic<bool> quiet_mode = false;
std::atomic<bool> progress_shown = false;

// A message's line starts at the left edge, over any progress line there.
const char* line_start() { return progress_shown.exchange(false) ? "\r\033[K" : ""; }

}  // namespace

void set_warning_sink(std::function<void(const std::string&)> sink) {
  std::lock_guard lock(sink_mutex);
  current_sink = std::move(sink);
}

void warn(const std::string& message) {
  const std::string line = printable(message);
  std::lock_guard lock(sink_mutex);
  if (current_sink) {
    current_sink(line);
  } else {
    std::fprintf(stderr, "%spipediff: warning: %s\n", line_start(), line.c_str());
  }
}

void set_progress_line_shown(bool shown) { progress_shown = shown; }

void set_quiet(bool quiet) { quiet_mode = quiet; }
bool quiet() { return quiet_mode; }

void note(const std::string& message) {
  if (!quiet()) {
    std::fprintf(stderr, "%spipediff: note: %s\n", line_start(), printable(message).c_str());
  }
}

WarningCapture::WarningCapture() {
  set_warning_sink([this](const std::string& m) { messages.push_back(m); });
}

WarningCapture::~WarningCapture() { set_warning_sink(nullptr); }

}  // namespace pipediff
