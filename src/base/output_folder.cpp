// Staging an output folder beside its target and renaming it into place.
#include "base/output_folder.h"

#include <cctype>
#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "base/output_file.h"

namespace pipediff {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what,
                       const std::error_code& ec) {
  if (!ec) throw InputError(path, 0, what);
  throw OutputError(path, what + ": " + output_error_reason(ec.value()), ec.value());
}

// Refuses a target that is not a folder of pipediff's own outputs.
void check_replaceable(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) {
    fail(path, "is not a folder; --out names a folder for the outputs", {});
  }
  // A sweep's folders (models/, failures/) are replaceable only beside the sweep.json it wrote:
  // a user's own models/ folder is never taken for pipediff's.
  const bool sweep_folder = fs::is_regular_file(fs::path(path) / "sweep.json", ec);
  for (const fs::directory_entry& entry : fs::directory_iterator(path, ec)) {
    const std::string name = entry.path().filename().string();
    const bool replaceable = entry.is_regular_file()
                                 ? replaceable_output_name(name)
                                 : entry.is_directory() && !entry.is_symlink() && sweep_folder &&
                                       (name == "models" || name == "failures");
    if (!replaceable) {
      throw InputError(path, 0,
                       "holds '" + name +
                           "', which pipediff did not write; give --out a new or empty folder, "
                           "or one an earlier run wrote");
    }
  }
  if (ec) fail(path, "cannot read the folder", ec);
}

}  // namespace

bool replaceable_output_name(std::string_view name) {
  for (std::string_view known : {"a.png", "b.png", "heatmap.png", "mask.png", "composite.png",
                                 "report.json", "report.html", "sweep.json", "summary.txt",
                                 "command-a.log", "command-b.log", "lesson.json", "lesson.txt"}) {
    if (name == known) return true;
  }
  // step-NN-RULE.png
  return name.size() > 13 && name.starts_with("step-") && std::isdigit((unsigned char)name[5]) &&
         std::isdigit((unsigned char)name[6]) && name[7] == '-' && name.ends_with(".png");
}

OutputFolder::OutputFolder(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw InputError("--out: an empty name; give a folder for the outputs");
  while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
  path_ = without_symbolic_links(path_);
  check_replaceable(path_);
  std::error_code ec;
  make_folder(fs::path(path_).parent_path(), path_);
  for (int attempt = 0; attempt < 100; ++attempt) {
    staging_ = unique_sibling_name(path_, "tmp");
    if (fs::create_directory(staging_, ec)) return;
    if (ec) fail(path_, "cannot make a folder beside it", ec);
  }
  fail(path_, "cannot find a free name for a folder beside it", {});
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::write(std::string_view name, std::string_view bytes) const {
  write_output_file(file(name), bytes, path_ + "/" + std::string(name));
}

std::string OutputFolder::file(std::string_view name) const {
  return staging_ + "/" + std::string(name);
}

void OutputFolder::commit() {
  check_replaceable(path_);  // checked again: the folder may have changed while drawing
  // Another run may be committing into the same folder: move whatever is there aside, rename
  // ours in, and try again if theirs arrived in between. Whoever renames last wins whole.
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::error_code ec;
    const std::string old = unique_sibling_name(path_, "old");
    bool moved_aside = false;
    if (fs::exists(fs::symlink_status(path_, ec))) {
      fs::rename(path_, old, ec);
      if (ec && ec != std::errc::no_such_file_or_directory) {
        fail(path_, "cannot move the earlier outputs aside", ec);
      }
      moved_aside = !ec;
    }
    fs::rename(staging_, path_, ec);
    if (moved_aside) {
      std::error_code ignored;
      fs::remove_all(old, ignored);
    }
    if (!ec) {
      committed_ = true;
      return;
    }
    if (ec != std::errc::directory_not_empty && ec != std::errc::file_exists) {
      fail(path_, "cannot move the outputs into place", ec);
    }
  }
  fail(path_, "cannot move the outputs into place: other runs keep writing it", {});
}

}  // namespace pipediff
