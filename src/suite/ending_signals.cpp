// Catching SIGTERM, SIGINT and SIGHUP for a suite run (ending_signals.h).
#include "suite/ending_signals.h"

#include <csignal>

namespace pipediff {
namespace {

volatile std::sig_atomic_t received = 0;
constexpr int ending[] = {SIGTERM, SIGINT, SIGHUP};

extern "C" void on_ending_signal(int signal) { received = signal; }

}  // namespace

CatchEndingSignals::CatchEndingSignals() {
  received = 0;
  struct sigaction action {};
  action.sa_handler = on_ending_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a wait for a lock or a poll returns at once
  for (int s : ending) sigaction(s, &action, nullptr);
}

CatchEndingSignals::~CatchEndingSignals() {
  for (int s : ending) std::signal(s, SIG_DFL);
}

int ending_signal() { return received; }

void stop_if_ending() {
  if (received) throw RunEnded{received};
}

}  // namespace pipediff
