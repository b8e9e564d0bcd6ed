// Where warnings go: stderr by default ("pipediff: warning: ..."), or a sink that a test or a
// report installs. WarningCapture collects them for the lifetime of a scope. Notes, and --quiet.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/error.h"

namespace pipediff {

// nullptr restores the default (print to stderr).
void set_warning_sink(std::function<void(const std::string&)> sink);

// --quiet, for scripts: no notes, no progress lines and no "wrote" lines. Warnings, errors and
// the figures a command exists to print still come.
void set_quiet(bool quiet);
bool quiet();

// Whether a progress line (session/progress_line.h) is on stderr now: a warning or a note then
// clears it before its own line, and the progress line is drawn again at its next tick.
void set_progress_line_shown(bool shown);

// What pipediff did that was not asked for in so many words (a rule a pipeline keeps at its own
// value): "pipediff: note: ..." on stderr, unless quiet.
void note(const std::string& message);

struct WarningCapture {
  WarningCapture();
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;
  std::vector<std::string> messages;
};

}  // namespace pipediff
