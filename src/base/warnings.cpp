// The warning sink behind warn(): stderr unless a sink is installed.
#include "base/warnings.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace pipediff {
namespace {

std::mutex sink_mutex;
std::function<void(const std::string&)> current_sink;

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
    std::fprintf(stderr, "pipediff: warning: %s\n", line.c_str());
  }
}

namespace {
std::atomic<bool> quiet_mode = false;
}  // namespace

void set_quiet(bool quiet) { quiet_mode = quiet; }
bool quiet() { return quiet_mode; }

void note(const std::string& message) {
  if (!quiet()) std::fprintf(stderr, "pipediff: note: %s\n", printable(message).c_str());
}

WarningCapture::WarningCapture() {
  set_warning_sink([this](const std::string& m) { messages.push_back(m); });
}

WarningCapture::~WarningCapture() { set_warning_sink(nullptr); }

}  // namespace pipediff
