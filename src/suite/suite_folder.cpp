// A suite run's --out folder: checked, locked, cleaned (suite_folder.h).
#include "suite/suite_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "base/error.h"
#include "base/output_file.h"
#include "base/warnings.h"
#include "suite/ending_signals.h"

namespace pipediff {
namespace fs = std::filesystem;
namespace {

// What a suite writes into its folder, besides the lock and the reports it is told to.
bool suite_entry(const std::string& name) {
  return name == "cases" || name == "generated" || name == ".work" ||
         name == SuiteFolder::lock_name;
}

// The first part of `inside`'s path below `folder`, or empty when it is not inside it.
std::string first_part_below(const fs::path& folder, const std::string& inside) {
  std::error_code ec;
  const fs::path relative =
      fs::weakly_canonical(inside, ec).lexically_relative(fs::weakly_canonical(folder, ec));
  if (ec || relative.empty() || *relative.begin() == ".." || *relative.begin() == ".") return "";
  return relative.begin()->string();
}

std::string holder_of(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? std::size_t(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "" : " (pid " + pid + ")";
}

}  // namespace

SuiteFolder::SuiteFolder(std::string path, const std::vector<std::string>& reports, bool wait) {
  if (path.empty()) throw InputError("--out: an empty name; give a folder for the cases' outputs");
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  path_ = without_symbolic_links(path);
  std::error_code ec;
  if (fs::exists(path_, ec) && !fs::is_directory(path_, ec)) {
    throw InputError(path, 0, "is not a folder; --out names a folder for the cases' outputs");
  }
  make_folder(path_, path);
  // Tried, as every output is before the first case (output_file.h).
  check_output_path(path_ + "/" + lock_name + ".probe", "--out");
  check_contents(reports);
  lock(wait);
  const Leftovers left = remove_leftovers();
  if (left.work || left.staging) {
    std::string what = left.work ? "its .work folder" : "";
    if (left.staging) {
      what += std::string(left.work ? " and " : "") + std::to_string(left.staging) + " case " +
              (left.staging == 1 ? "folder" : "folders") + " it had not finished";
    }
    note("removed what an interrupted run left in " + path + ": " + what);
  }
}

SuiteFolder::~SuiteFolder() {
  remove_leftovers();
  if (lock_ >= 0) ::close(lock_);
}

void SuiteFolder::check_contents(const std::vector<std::string>& reports) const {
  std::error_code ec;
  if (fs::exists(fs::path(path_) / lock_name, ec)) return;  // a suite's folder
  for (const fs::directory_entry& entry : fs::directory_iterator(path_, ec)) {
    const std::string name = entry.path().filename().string();
    if (suite_entry(name)) continue;
    bool report = false;
    for (const std::string& r : reports) report = report || first_part_below(path_, r) == name;
    if (report) continue;
    throw InputError(path_, 0,
                     "holds '" + name +
                         "', which pipediff suite did not write; give --out a new or empty "
                         "folder, or one a suite run wrote");
  }
}

void SuiteFolder::lock(bool wait) {
  const std::string file = path_ + "/" + lock_name;
  lock_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0)
    throw OutputError(file, "cannot make the lock file: " + std::string(std::strerror(errno)),
                      errno);
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) {
      throw OutputError(file, "cannot lock it: " + std::string(std::strerror(errno)), errno);
    }
    const std::string holder = holder_of(lock_);
    if (!wait) {
      throw InputError(path_, 0,
                       "is in use by another suite run" + holder +
                           "; let it end, pass --wait to wait for it, or give --out another "
                           "folder");
    }
    note("waiting for the suite run" + holder + " that holds " + path_ + " to end");
    while (::flock(lock_, LOCK_EX) != 0) {
      if (errno != EINTR) {
        throw OutputError(file, "cannot lock it: " + std::string(std::strerror(errno)), errno);
      }
      stop_if_ending();
    }
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_, 0) != 0 || ::pwrite(lock_, pid.data(), pid.size(), 0) < 0) {
    // The pid is for messages only: the lock holds without it.
  }
}

SuiteFolder::Leftovers SuiteFolder::remove_leftovers() const {
  std::error_code ec;
  Leftovers left;
  if (fs::exists(fs::path(path_) / ".work", ec)) {
    fs::remove_all(fs::path(path_) / ".work", ec);
    left.work = true;
  }
  // A case folder is written beside its place and renamed in (output_folder.h): one that was
  // never renamed, or an earlier one moved aside and not yet removed.
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(path_) / "cases", ec)) {
    const std::string name = entry.path().filename().string();
    if (is_sibling_name(name, "tmp") || is_sibling_name(name, "old")) {
      fs::remove_all(entry.path(), ec);
      ++left.staging;
    }
  }
  return left;
}

}  // namespace pipediff
