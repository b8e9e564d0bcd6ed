// The signals that end a suite run (SIGTERM, SIGINT, SIGHUP), caught rather than left to end the
// process at once: the run notices, ends its workers and what they started, removes its staging
// folders, says which signal ended it and exits with 128 + its number, as a shell reports one.
#pragma once

namespace pipediff {

class CatchEndingSignals {
 public:
  // From here on an ending signal is recorded, and interrupts a blocking call (EINTR).
  CatchEndingSignals();
  // The default actions again.
  ~CatchEndingSignals();
  CatchEndingSignals(const CatchEndingSignals&) = delete;
  CatchEndingSignals& operator=(const CatchEndingSignals&) = delete;
};

// The ending signal that came while a CatchEndingSignals lived, or 0.
int ending_signal();

// Thrown where a run notices an ending signal; the suite command prints it and exits 128 + it.
struct RunEnded {
  int signal;
};

// Throws RunEnded when an ending signal has come.
void stop_if_ending();

}  // namespace pipediff
