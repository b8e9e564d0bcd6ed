// Adopting, listing and ending a suite's processes (child_processes.h).
#include "suite/child_processes.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace pipediff {
namespace {

// The parent pid in /proc/PID/stat: the fourth field, after the command name in parentheses
// (which may itself hold spaces and parentheses: the last ')' ends it).
pid_t parent_of(const char* pid) {
  char path[64];
  std::snprintf(path, sizeof path, "/proc/%s/stat", pid);
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  char text[512];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  if (n <= 0) return -1;
  text[n] = '\0';
  const char* end = std::strrchr(text, ')');
  if (!end) return -1;
  char state = 0;
  int parent = -1;
  if (std::sscanf(end + 1, " %c %d", &state, &parent) != 2) return -1;
  return parent;
}

}  // namespace

void adopt_orphans() { ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0); }

bool die_with_parent(pid_t parent, int signal) {
  ::prctl(PR_SET_PDEATHSIG, signal, 0, 0, 0);
  // The parent may have ended between fork and prctl: then no signal will come.
  return ::getppid() == parent;
}

void reset_signals_for_exec() {
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD}) std::signal(s, SIG_DFL);
}

std::vector<pid_t> child_processes() {
  std::vector<pid_t> children;
  DIR* proc = ::opendir("/proc");
  if (!proc) return children;
  const pid_t self = ::getpid();
  while (const dirent* entry = ::readdir(proc)) {
    if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
    if (parent_of(entry->d_name) == self) children.push_back(pid_t(std::atoi(entry->d_name)));
  }
  ::closedir(proc);
  return children;
}

int end_children_except(const std::vector<pid_t>& keep) {
  int ended = 0;
  // Each round reaps what it killed; reaping a process hands its own children to this one (the
  // kernel reparents them before the reap returns), so the next round finds them.
  for (int round = 0; round < 1000; ++round) {
    std::vector<pid_t> others;
    for (pid_t child : child_processes()) {
      if (std::find(keep.begin(), keep.end(), child) == keep.end()) others.push_back(child);
    }
    if (others.empty()) break;
    for (pid_t child : others) ::kill(child, SIGKILL);
    for (pid_t child : others) {
      while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
      }
      ++ended;
    }
  }
  return ended;
}

const char* signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
    default: return "a signal";
  }
}

}  // namespace pipediff
