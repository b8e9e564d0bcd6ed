// What a case's folder holds, as the reports show it: a diff's composite, or, for a case whose
// command failed before anything was compared, that command's output (case_runner.cpp keeps it).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace pipediff {

// The names a command's output is kept under in its case's folder, side A's and side B's.
inline constexpr std::array<const char*, 2> command_log_names = {"command-a.log", "command-b.log"};

struct CaseFolderContents {
  // Whether to show composite.png: false only where the folder is there without one (a folder
  // that cannot be read, or is elsewhere, is taken to hold what a diff writes).
  bool composite = true;
  std::vector<std::string> command_logs;  // those of command_log_names that are there
};

CaseFolderContents case_folder_contents(const std::filesystem::path& folder);

}  // namespace pipediff
