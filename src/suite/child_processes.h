// The processes a suite starts, and how every one of them ends with the run. The runner and each
// worker adopt their orphans (PR_SET_CHILD_SUBREAPER): what an outside renderer leaves running,
// a background job or a setsid daemon, comes back to them when its parent exits, instead of
// to init, and is killed when its case ends. A worker dies with the runner (PR_SET_PDEATHSIG),
// and a command with its worker, so that even `kill -9` of the runner leaves nothing behind.
#pragma once

#include <sys/types.h>

#include <csignal>
#include <vector>

namespace pipediff {

// Makes this process the reaper of its orphaned descendants. Idempotent.
void adopt_orphans();

// In a child between fork and exec: `signal` is sent to it when the process that forked it
// ends. Returns false when that process (`parent`) has ended already, and the child should go.
bool die_with_parent(pid_t parent, int signal);

// In a child between fork and exec: the signal mask emptied and every disposition a parent may
// have set (SIGPIPE ignored, SIGINT caught) back to its default, as a program expects to start.
void reset_signals_for_exec();

// This process's children, from /proc: what it forked and what it adopted.
std::vector<pid_t> child_processes();

// Kills (SIGKILL) and reaps every child of this process except those in `keep`, then what they
// leave behind as it is adopted in turn, until nothing else is left. Returns how many it ended.
int end_children_except(const std::vector<pid_t>& keep);

// The signal that ends a run, as a name: "SIGTERM", "SIGINT", "SIGHUP".
const char* signal_name(int signal);

}  // namespace pipediff
