// Running an outside renderer's command for a suite case: through /bin/sh in the manifest's
// folder, in a process group of its own that dies with the worker, its output kept up to a cap,
// and nothing it started left running once it exits.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace pipediff {

// The most of a command's output (stdout and stderr together) that is kept; the rest is
// counted and dropped, so that a command printing without end cannot fill the disk.
constexpr std::uint64_t max_command_log_bytes = 4u << 20;

struct CommandRun {
  int status = 0;                  // the shell's wait status
  std::uint64_t output_bytes = 0;  // everything it wrote, kept or not
  int leftovers = 0;               // processes it left running, ended when it exited
};

// Runs `command` through /bin/sh in `folder`, stdin from /dev/null, stdout and stderr into the
// file `log` (the first max_command_log_bytes of them). When the shell exits, its process group
// is killed, and every process it left behind (this process adopts them: child_processes.h) with
// it. Throws OutputError when the log cannot be made, InputError when no process can be started.
CommandRun run_outside_command(const std::string& command, const std::string& folder,
                               const std::string& log);

// The process group of the command running now, or 0: what a worker kills when it must end at
// once (its runner has gone).
pid_t running_command_group();

}  // namespace pipediff
