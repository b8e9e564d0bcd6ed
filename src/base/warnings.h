// Where warnings go: stderr by default ("pipediff: warning: ..."), or a sink that a test or a
// report installs. WarningCapture collects them for the lifetime of a scope.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/error.h"

namespace pipediff {

// nullptr restores the default (print to stderr).
void set_warning_sink(std::function<void(const std::string&)> sink);

struct WarningCapture {
  WarningCapture();
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;
  std::vector<std::string> messages;
};

}  // namespace pipediff
