// Output files: what a path names decides how it is written (output_file.h).
#include "base/output_file.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "base/error.h"

namespace pipediff {
namespace fs = std::filesystem;
namespace {}  // namespace

// What went wrong, in words a user can act on, with the system's own reason.
std::string output_error_reason(int error) {
  const std::string system = " (" + std::string(std::strerror(error)) + ")";
  switch (error) {
    case ENOSPC:
    case EDQUOT: return "the disk is full" + system + "; free some space and run again";
    case EROFS: return "its file system is read-only" + system + "; write it elsewhere";
    case EACCES:
    case EPERM: return "permission denied" + system + "; check its folder's permissions";
    case ENOENT: return "its folder does not exist" + system;
    case EFBIG: return "it is larger than a file may be here" + system;
    case EIO: return "an I/O error" + system + "; check the disk";
    default: return std::strerror(error);
  }
}

void make_folder(const std::filesystem::path& folder, const std::string& shown) {
  std::error_code ec, made;
  if (folder.empty() || fs::is_directory(folder, ec)) return;
  fs::create_directories(folder, made);
  if (!fs::is_directory(folder, ec)) {
    const int error = made ? made.value() : ENOTDIR;
    throw OutputError(
        shown, "its folder " + folder.string() + " cannot be made: " + output_error_reason(error),
        error);
  }
}

namespace {

[[noreturn]] void fail(const std::string& shown, const std::string& what, int error) {
  throw OutputError(shown, what + ": " + output_error_reason(error), error);
}

[[noreturn]] void fail_loop(const std::string& shown) {
  throw InputError(shown, 0,
                   "is a symbolic link loop (" + std::string(std::strerror(ELOOP)) +
                       "); point the link at a file");
}

// Where the link at `link` that reads `target` points: a relative target is relative to the
// link's own folder.
std::string link_target(const std::string& link, std::string_view target) {
  if (target.starts_with('/')) return std::string(target);
  return (fs::path(link).parent_path() / target).string();
}

// How an output path is written, once its symbolic links are followed.
struct Target {
  enum class How { replace, in_place } how;
  std::string path;  // what to open or rename over
};

Target resolve(const std::string& path, const std::string& shown) {
  if (path.back() == '/') {
    throw InputError(shown, 0, "ends in '/', so it names a folder; name a file to write");
  }
  std::string at = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat info {};
    if (::lstat(at.c_str(), &info) != 0) {
      if (errno == ENOENT) return {Target::How::replace, at};
      if (errno == ENOTDIR) {
        throw InputError(shown, 0, "a folder on its path is a file; check the path");
      }
      fail(shown, "cannot look at it", errno);
    }
    if (S_ISLNK(info.st_mode)) {
      // A link to a device, a FIFO or (through /proc) a pipe or a terminal is written through
      // the link itself: /proc/self/fd/1's target "pipe:[1234]" is no path to follow.
      struct stat target {};
      if (::stat(at.c_str(), &target) == 0 && !S_ISREG(target.st_mode) &&
          !S_ISDIR(target.st_mode) && !S_ISSOCK(target.st_mode)) {
        return {Target::How::in_place, at};
      }
      char link[PATH_MAX];
      const ssize_t n = ::readlink(at.c_str(), link, sizeof link);
      if (n < 0) fail(shown, "cannot read the symbolic link", errno);
      at = link_target(at, std::string_view(link, std::size_t(n)));
      continue;
    }
    if (S_ISREG(info.st_mode)) return {Target::How::replace, at};
    if (S_ISDIR(info.st_mode)) {
      throw InputError(shown, 0, "is a folder; name a file to write");
    }
    if (S_ISSOCK(info.st_mode)) {
      throw InputError(shown, 0, "is a socket; name a file to write");
    }
    return {Target::How::in_place, at};  // a FIFO, a character or a block device
  }
  fail_loop(shown);
}

void write_all(int fd, std::string_view bytes, const std::string& shown) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd ready{fd, POLLOUT, 0};  // standard output may have been left non-blocking
      ::poll(&ready, 1, -1);
      continue;
    }
    if (n <= 0) fail(shown, "cannot write it", n < 0 ? errno : EIO);
    written += std::size_t(n);
  }
}

void write_in_place(const Target& target, std::string_view bytes, const std::string& shown) {
  std::fflush(stdout);  // /dev/stdout, say: what was printed before comes before
  // O_NONBLOCK: a FIFO with no reader fails (ENXIO) instead of waiting for one forever.
  const int fd = ::open(target.path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0 && errno == ENXIO) {
    throw OutputError(shown, "is a FIFO that nothing reads; start its reader first", ENXIO);
  }
  if (fd < 0) fail(shown, "cannot open it", errno);
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  try {
    write_all(fd, bytes, shown);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail(shown, "cannot write it", errno);
}

// Beside the target under a fresh temporary name (created exclusively, so two writers never
// share one), then renamed over it.
void write_replacing(const Target& target, std::string_view bytes, const std::string& shown) {
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = unique_sibling_name(target.path, "tmp");
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) fail(shown, "cannot make a file in its folder", errno);
  }
  if (fd < 0) fail(shown, "cannot find a free temporary name beside it", EEXIST);
  try {
    write_all(fd, bytes, shown);
  } catch (...) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(shown, "cannot write it", error);
  }
  if (std::rename(temp.c_str(), target.path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(shown, "cannot replace the file", error);
  }
}

}  // namespace

void write_output_file(const std::string& path, std::string_view bytes,
                       const std::string& shown_as) {
  const std::string& shown = shown_as.empty() ? path : shown_as;
  if (path == "-") {
    std::fflush(stdout);  // what was printed before comes before
    write_all(1, bytes, "standard output");
    return;
  }
  if (path.empty()) throw InputError("an empty file name; give a file to write");
  const Target target = resolve(path, shown);
  if (target.how == Target::How::in_place) {
    write_in_place(target, bytes, shown);
  } else {
    write_replacing(target, bytes, shown);
  }
}

void check_output_path(const std::string& path, std::string_view option) {
  if (path == "-") return;
  if (path.empty()) {
    throw InputError(std::string(option) + ": an empty file name; give a file to write");
  }
  const Target target = resolve(path, path);
  if (target.how == Target::How::in_place) {
    if (::access(target.path.c_str(), W_OK) != 0) fail(path, "cannot be written", errno);
    return;
  }
  // As diff, explain, sweep and suite make their --out folders: the folders an output goes in
  // are made, here, before the work.
  make_folder(fs::path(target.path).parent_path(), path);
  // Tried, not guessed from permission bits (root passes those; a read-only mount does not).
  const std::string probe = unique_sibling_name(target.path, "tmp");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, "cannot be written", errno);
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_png_output_path(const std::string& path, std::string_view option) {
  if (path == "-") return;
  std::error_code ec;
  if (path.empty() || std::filesystem::is_directory(path, ec)) check_output_path(path, option);
  // A device, a FIFO or a /proc link has no name to hold to: what it is decides. Through a
  // link, the name of the file it names.
  const Target target = resolve(path, path);
  if (target.how == Target::How::in_place) {
    check_output_path(path, option);
    return;
  }
  const std::string extension = std::filesystem::path(target.path).extension().string();
  std::string lower;
  for (char c : extension) lower += char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (lower != ".png") {
    throw InputError(path, 0,
                     std::string(option) +
                         " writes PNG only: name the file .png, or - for "
                         "standard output");
  }
  check_output_path(path, option);
}

bool is_standard_output(const std::string& path) {
  if (path == "-") return true;
  struct stat named {
  }, out{};
  return !path.empty() && ::stat(path.c_str(), &named) == 0 && ::fstat(1, &out) == 0 &&
         !S_ISREG(named.st_mode) && named.st_dev == out.st_dev && named.st_ino == out.st_ino;
}

bool remove_earlier_output(const std::string& path) {
  if (path.empty() || path == "-") return false;
  const Target target = resolve(path, path);
  if (target.how != Target::How::replace) return false;
  // The temporary files of a write that was killed halfway go too.
  std::error_code ec;
  const fs::path file(target.path);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const std::string prefix = file.filename().string() + ".";
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() == prefix.size() + 10 && name.starts_with(prefix) &&
        is_sibling_name(name, "tmp")) {
      fs::remove(entry.path(), ec);
    }
  }
  return ::unlink(target.path.c_str()) == 0;
}

std::string without_symbolic_links(const std::string& path) {
  std::string at = path;
  for (int hop = 0; hop < 40; ++hop) {
    char link[PATH_MAX];
    const ssize_t n = ::readlink(at.c_str(), link, sizeof link);
    if (n < 0) return at;  // no link (EINVAL) or nothing there
    at = link_target(at, std::string_view(link, std::size_t(n)));
  }
  fail_loop(path);
}

std::string unique_sibling_name(const std::string& path, std::string_view tag) {
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937 random(std::random_device{}());
  std::string name = path + "." + std::string(tag) + "-";
  for (int i = 0; i < 6; ++i) name += alphabet[random() % (sizeof(alphabet) - 1)];
  return name;
}

bool is_sibling_name(std::string_view name, std::string_view tag) {
  // ".TAG-xxxxxx" at the end of the name
  const std::size_t suffix = tag.size() + 8;
  if (name.size() < suffix) return false;
  const std::string_view end = name.substr(name.size() - suffix);
  if (end[0] != '.' || end.substr(1, tag.size()) != tag || end[tag.size() + 1] != '-') return false;
  for (char c : end.substr(tag.size() + 2)) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))) return false;
  }
  return true;
}

}  // namespace pipediff
