// What a case's folder holds, for the JUnit and HTML reports.
#include "suite/case_folder.h"

namespace pipediff {

CaseFolderContents case_folder_contents(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  CaseFolderContents contents;
  contents.composite = !fs::is_directory(folder, ec) || fs::exists(folder / "composite.png", ec);
  for (const char* log : command_log_names) {
    if (fs::exists(folder / log, ec)) contents.command_logs.push_back(log);
  }
  return contents;
}

}  // namespace pipediff
