// Temporary file and rename, so a reader never sees half an output.
#include "base/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "base/error.h"

namespace pipediff {

namespace {

[[noreturn]] void fail_write(const std::string& path, const std::string& what, int error) {
  throw InputError(
      path, 0,
      what + " (" + std::strerror(error) + "); check that the folder exists and can be written");
}

}  // namespace

void check_output_path(const std::string& path, std::string_view option) {
  namespace fs = std::filesystem;
  if (path.empty())
    throw InputError(std::string(option) + ": an empty file name; give a file to write");
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(path, 0, "is a folder; " + std::string(option) + " names a file to write");
  }
  // As diff, explain, sweep and suite make their --out folders: the folders an output goes in
  // are made, here, before the work.
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (!fs::is_directory(parent, ec)) {
      throw InputError(path, 0,
                       "its folder " + parent.string() + " cannot be made" +
                           (ec ? " (" + ec.message() + ")" : std::string()) +
                           "; check the path and its permissions");
    }
  }
}

void check_png_output_path(const std::string& path, std::string_view option) {
  if (path == "-") return;
  std::error_code ec;
  if (path.empty() || std::filesystem::is_directory(path, ec)) check_output_path(path, option);
  const std::string extension = std::filesystem::path(path).extension().string();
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

std::string unique_sibling_name(const std::string& path, std::string_view tag) {
  static const char alphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937 random(std::random_device{}());
  std::string name = path + "." + std::string(tag) + "-";
  for (int i = 0; i < 6; ++i) name += alphabet[random() % (sizeof(alphabet) - 1)];
  return name;
}

// Beside `path` under a fresh temporary name (created exclusively, so two writers never share
// one), then renamed over `path`: a reader never sees a half-written file, and a failed write
// leaves the old file in place.
void write_file_atomically(const std::string& path, std::string_view bytes) {
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = unique_sibling_name(path, "tmp");
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) fail_write(path, "cannot create a file beside it", errno);
  }
  if (fd < 0) fail_write(path, "cannot find a free temporary name beside it", EEXIST);

  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(temp.c_str());
      fail_write(path, "cannot write it", error);
    }
    written += std::size_t(n);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail_write(path, "cannot write it", error);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail_write(path, "cannot replace the file", error);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string last_line_of(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const InputError&) {
    return "";
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto at = text.rfind('\n');
  return printable(at == std::string::npos ? text : text.substr(at + 1));
}

}  // namespace pipediff
