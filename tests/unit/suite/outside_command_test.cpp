// An outside renderer's command: its status, its output kept up to the cap and counted beyond,
// and every process it leaves behind ended when it exits, checked with kill(pid, 0) on the pids
// the command itself printed.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "suite/child_processes.h"
#include "suite/outside_command.h"
#include "temp_dir.h"

using namespace pipediff;

namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool alive(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

}  // namespace

TEST(OutsideCommand, StatusAndOutputInTheLog) {
  TempDir dir;
  const CommandRun run =
      run_outside_command("echo out; echo err >&2; pwd; exit 3", dir.str(), dir.file("log"));
  ASSERT_TRUE(WIFEXITED(run.status));
  EXPECT_EQ(WEXITSTATUS(run.status), 3);
  // It ran in the folder it was given, its two streams into one log.
  EXPECT_EQ(contents(dir.file("log")),
            "out\nerr\n" + std::filesystem::canonical(dir.str()).string() + "\n");
  EXPECT_EQ(run.output_bytes, contents(dir.file("log")).size());
  EXPECT_EQ(run.leftovers, 0);
}

TEST(OutsideCommand, OutputPastTheCapIsCountedAndDropped) {
  TempDir dir;
  const std::uint64_t written = max_command_log_bytes + 123457;
  const CommandRun run = run_outside_command(
      "head -c " + std::to_string(written) + " /dev/zero | tr '\\0' x", dir.str(), dir.file("log"));
  EXPECT_EQ(WEXITSTATUS(run.status), 0);
  EXPECT_EQ(run.output_bytes, written);
  EXPECT_EQ(std::filesystem::file_size(dir.file("log")), max_command_log_bytes);
}

TEST(OutsideCommand, WhatItLeavesRunningIsEndedWhenItExits) {
  TempDir dir;
  // A background job (in the command's group) and a daemon that left it (setsid), each
  // printing its pid; the command exits at once and does not wait for either.
  const CommandRun run = run_outside_command(
      "sleep 300 & echo $!; setsid sh -c 'echo $$ > daemon.pid; exec sleep 300' & "
      "while [ ! -s daemon.pid ]; do sleep 0.01; done; cat daemon.pid; exit 0",
      dir.str(), dir.file("log"));
  EXPECT_EQ(WEXITSTATUS(run.status), 0);
  std::istringstream pids(contents(dir.file("log")));
  int count = 0;
  for (pid_t pid; pids >> pid; ++count) EXPECT_FALSE(alive(pid)) << "pid " << pid << " lives on";
  EXPECT_EQ(count, 2);
  EXPECT_EQ(run.leftovers, 2);
  EXPECT_TRUE(child_processes().empty());
}

TEST(ChildProcesses, OrphansComeBackAndAreEnded) {
  adopt_orphans();
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    // A grandchild in a session of its own; its parent exits at once, orphaning it.
    if (::fork() == 0) {
      ::setsid();
      const pid_t self = ::getpid();
      (void)!::write(pipe_ends[1], &self, sizeof self);
      ::pause();
      ::_exit(0);
    }
    ::_exit(0);
  }
  ::close(pipe_ends[1]);
  pid_t grandchild = -1;
  ASSERT_EQ(::read(pipe_ends[0], &grandchild, sizeof grandchild), ssize_t(sizeof grandchild));
  ::close(pipe_ends[0]);
  ::waitpid(child, nullptr, 0);
  // Reparented to this process, which adopted its orphans; kept when asked, ended otherwise.
  std::vector<pid_t> children = child_processes();
  EXPECT_EQ(children, std::vector<pid_t>{grandchild});
  EXPECT_EQ(end_children_except({grandchild}), 0);
  EXPECT_TRUE(alive(grandchild));
  EXPECT_EQ(end_children_except({}), 1);
  EXPECT_FALSE(alive(grandchild));
}
