// An outside renderer's command, run and ended whole (outside_command.h).
#include "suite/outside_command.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "base/error.h"
#include "suite/child_processes.h"

namespace pipediff {
namespace {

std::atomic<pid_t> running_group{0};

struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// The command's output into the log, up to the cap.
class Capture {
 public:
  Capture(int log, const std::string& path) : log_(log), path_(path) {}

  // Reads what the pipe holds now; false at its end, or when a non-blocking pipe is empty.
  bool read_from(int pipe) {
    char buffer[65536];
    const ssize_t n = ::read(pipe, buffer, sizeof buffer);
    if (n < 0) return errno == EINTR;
    if (n == 0) return false;
    const std::uint64_t room = total_ < max_command_log_bytes ? max_command_log_bytes - total_ : 0;
    const std::size_t kept = std::size_t(std::min<std::uint64_t>(room, std::uint64_t(n)));
    for (std::size_t done = 0; done < kept;) {
      const ssize_t w = ::write(log_, buffer + done, kept - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0)
        throw OutputError(
            path_,
            "cannot write the command's output: " + std::string(std::strerror(w < 0 ? errno : EIO)),
            w < 0 ? errno : EIO);
      done += std::size_t(w);
    }
    total_ += std::uint64_t(n);
    return true;
  }

  std::uint64_t total() const { return total_; }

 private:
  int log_;
  const std::string& path_;
  std::uint64_t total_ = 0;
};

pid_t start(const std::string& command, const std::string& folder, int output) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // The child: a group of its own (the worker kills it whole), gone when the worker goes.
  ::setpgid(0, 0);
  if (!die_with_parent(parent, SIGKILL)) ::_exit(127);
  reset_signals_for_exec();
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) ::dup2(null, 0);
  ::dup2(output, 1);
  ::dup2(output, 2);
  if (::chdir(folder.c_str()) != 0) ::_exit(127);
  ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
  ::_exit(127);
}

// The command's group killed, and every process it left behind; returns how many there were.
int end_group(pid_t group) {
  ::kill(-group, SIGKILL);
  running_group = 0;
  return end_children_except({});
}

}  // namespace

CommandRun run_outside_command(const std::string& command, const std::string& folder,
                               const std::string& log) {
  adopt_orphans();
  Descriptor log_file{::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
  if (log_file.fd < 0) {
    throw OutputError(log, "cannot make the command's log: " + std::string(std::strerror(errno)),
                      errno);
  }
  int pipe_ends[2];
  if (::pipe2(pipe_ends, O_CLOEXEC) != 0) {
    throw InputError("could not make a pipe for the command: " + std::string(std::strerror(errno)));
  }
  Descriptor from{pipe_ends[0]};
  const pid_t pid = start(command, folder, pipe_ends[1]);
  ::close(pipe_ends[1]);
  if (pid < 0) throw InputError("could not start the command (fork)");
  ::setpgid(pid, pid);  // here too: the group exists before anything may kill it
  running_group = pid;
  // Readable when the shell has exited: a background job that keeps the pipe open must not
  // keep the case waiting for its end.
  Descriptor exited{int(::syscall(SYS_pidfd_open, pid, 0))};

  Capture capture(log_file.fd, log);
  CommandRun run;
  bool reaped = false, open = true;
  try {
    while (!reaped) {
      pollfd ready[2];
      nfds_t count = 0;
      if (open) ready[count++] = {from.fd, POLLIN, 0};
      if (exited.fd >= 0) ready[count++] = {exited.fd, POLLIN, 0};
      // Without a pidfd (a kernel before 5.3) the shell's end is looked for every 50 ms.
      if (::poll(ready, count, exited.fd >= 0 ? -1 : 50) < 0 && errno != EINTR) break;
      if (open && (ready[0].revents & (POLLIN | POLLHUP | POLLERR))) {
        open = capture.read_from(from.fd);
      }
      const pid_t done = ::waitpid(pid, &run.status, WNOHANG);
      reaped = done == pid || (done < 0 && errno != EINTR);
    }
    if (!reaped) {  // poll itself failed: the command is ended, not waited for
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &run.status, 0) < 0 && errno == EINTR) {
      }
    }
    // What the shell wrote before it exited, still in the pipe; not what its leftovers write
    // after.
    ::fcntl(from.fd, F_SETFL, O_NONBLOCK);
    for (int reads = 0; open && reads < 64 && capture.read_from(from.fd); ++reads) {
    }
  } catch (...) {
    end_group(pid);
    throw;
  }
  run.leftovers = end_group(pid);
  run.output_bytes = capture.total();
  return run;
}

pid_t running_command_group() { return running_group; }

}  // namespace pipediff
