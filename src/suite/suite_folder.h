// The suite's --out folder for one run. Made and tried for writing before the first case;
// refused when it holds files that no suite wrote; locked, so that a second run into it is
// refused (naming the pid that holds it) or waits; cleaned of what an interrupted run left (its
// .work folder and the staging folders of case folders it had not committed), saying so.
#pragma once

#include <string>
#include <vector>

namespace pipediff {

class SuiteFolder {
 public:
  // The file that marks a folder as a suite's and holds its lock (flock: the kernel lets go of
  // it when its holder ends, however it ends, so no stale lock can outlive a run).
  static constexpr const char* lock_name = ".pipediff-suite.lock";

  // `reports`: the run's report files and --html folder, which may lie inside the folder.
  // `wait`: wait for the run that holds the lock, instead of refusing. Throws InputError naming
  // the folder and what is wrong; RunEnded when an ending signal comes while it waits.
  SuiteFolder(std::string path, const std::vector<std::string>& reports, bool wait);
  // Removes the run's .work folder and staging folders, then lets go of the lock.
  ~SuiteFolder();
  SuiteFolder(const SuiteFolder&) = delete;
  SuiteFolder& operator=(const SuiteFolder&) = delete;

  const std::string& path() const { return path_; }

 private:
  void check_contents(const std::vector<std::string>& reports) const;
  void lock(bool wait);
  // The run's .work folder and the case folders it was still writing (a run's own at its end;
  // an interrupted run's at the next one's start).
  struct Leftovers {
    bool work = false;
    int staging = 0;
  };
  Leftovers remove_leftovers() const;

  std::string path_;
  int lock_ = -1;
};

}  // namespace pipediff
