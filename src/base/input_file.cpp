// Opening without blocking, refusing what is not a regular file, reading whole.
#include "base/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "base/error.h"

namespace pipediff {
namespace {

// A descriptor closed on every path out.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

[[noreturn]] void fail_open(const std::string& path, int error) {
  switch (error) {
    case ENOENT: throw InputError(path, 0, "no such file; check the path and its spelling");
    case ENOTDIR:
      throw InputError(path, 0, "a folder on its path is a file; check the path and its spelling");
    case ELOOP:
      throw InputError(path, 0,
                       "is a symbolic link loop (" + std::string(std::strerror(error)) +
                           "); point the link at a file");
    case EACCES:
    case EPERM:
      throw InputError(
          path, 0,
          "cannot be opened (" + std::string(std::strerror(error)) + "); check its permissions");
    default:
      throw InputError(path, 0, "cannot be opened (" + std::string(std::strerror(error)) + ")");
  }
}

}  // namespace

std::string_view file_type_name(unsigned mode) {
  switch (mode & S_IFMT) {
    case S_IFREG: return "a regular file";
    case S_IFDIR: return "a folder";
    case S_IFIFO: return "a FIFO (named pipe)";
    case S_IFCHR: return "a character device";
    case S_IFBLK: return "a block device";
    case S_IFSOCK: return "a socket";
    case S_IFLNK: return "a symbolic link";
    default: return "not a file";
  }
}

std::string read_input_file(const std::string& path, std::string_view kind) {
  if (path.empty()) throw InputError("an empty file name where " + std::string(kind) + " goes");
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of waiting for one.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) fail_open(path, errno);
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) fail_open(path, errno);
  if (!S_ISREG(info.st_mode)) {
    throw InputError(path, 0,
                     "is " + std::string(file_type_name(info.st_mode)) + ", not " +
                         std::string(kind) + "; give the path of a regular file");
  }
  if (info.st_size > max_input_file_bytes) {
    throw InputError(path, 0,
                     "is " + std::to_string(info.st_size) + " bytes; pipediff reads " +
                         std::string(kind) + " whole, and files of at most 2 GiB");
  }
  const int flags = ::fcntl(file.fd, F_GETFL);
  if (flags >= 0) ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK);
  std::string bytes;
  // One byte more than its size, so that reaching the end needs no second buffer.
  bytes.resize(std::size_t(info.st_size) + 1);
  std::size_t got = 0;
  // Read to the end, not to st_size: a file that grows while it is read is read as it ends.
  for (;;) {
    if (got == bytes.size()) {
      if (std::ssize(bytes) >= max_input_file_bytes) {
        throw InputError(path, 0,
                         "grew past 2 GiB while it was read; pipediff reads files of "
                         "at most 2 GiB");
      }
      bytes.resize(std::max<std::size_t>(bytes.size() * 2, 4096));
    }
    const ssize_t n = ::read(file.fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw InputError(path, 0,
                       "cannot be read (" + std::string(std::strerror(errno)) +
                           "); check the file and its disk");
    }
    if (n == 0) break;
    got += std::size_t(n);
  }
  bytes.resize(got);
  return bytes;
}

std::string last_line_of(const std::string& path, std::size_t limit) {
  // Only the end of the log is read: a command may have printed gigabytes before its last line.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  struct stat info {};
  if (file.fd < 0 || ::fstat(file.fd, &info) != 0 || !S_ISREG(info.st_mode)) return "";
  constexpr off_t tail = 64 * 1024;
  const off_t from = info.st_size > tail ? info.st_size - tail : 0;
  std::string text(std::size_t(info.st_size - from), '\0');
  const ssize_t n = ::pread(file.fd, text.data(), text.size(), from);
  text.resize(n > 0 ? std::size_t(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto at = text.rfind('\n');
  if (at == std::string::npos && from > 0) {  // the line began before the end that was read
    return printable(cut_at_character(text, limit)) + "... (a line of over 64 KiB)";
  }
  return printable(clipped(at == std::string::npos ? text : text.substr(at + 1), limit));
}

}  // namespace pipediff
