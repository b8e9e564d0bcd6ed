// OutputFolder: a folder of outputs (diff's pictures and reports, explain's steps) written whole
// or not at all. Files go into a fresh folder beside the target; commit() renames it into place,
// replacing what an earlier run of pipediff left there; a folder never committed is removed. So
// a failure leaves nothing new, and two runs into one folder leave one run's files, never a mix.
#pragma once

#include <string>
#include <string_view>

namespace pipediff {

class OutputFolder {
 public:
  // Throws InputError naming `path` and the reason when it is a file, holds anything but
  // pipediff's own outputs (which it would replace: see replaceable_output_name), or the folder
  // beside it cannot be made. Missing parent folders are made. A symbolic link is followed: the
  // folder it names is the one replaced, and the link stays.
  explicit OutputFolder(std::string path);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes the output `name` (a path inside the folder) into staging(): the folder beside the
  // target that the outputs are written into until commit. An error names the file as it will
  // be after commit (out/report.json), not its staging copy.
  void write(std::string_view name, std::string_view bytes) const;
  // Where the output `name` is before commit, for what must know the path itself.
  std::string file(std::string_view name) const;
  const std::string& staging() const { return staging_; }
  const std::string& path() const { return path_; }

  // Moves the written folder into place (InputError if it cannot).
  void commit();

 private:
  std::string path_, staging_;
  bool committed_ = false;
};

// Whether an entry of an existing output folder is one pipediff writes there, which a new run
// may replace: diff's a.png, b.png, heatmap.png, mask.png, composite.png, report.json and
// report.html, a suite case's command-a.log and command-b.log, explain's step-NN-*.png, sweep's
// sweep.json and summary.txt (and, beside a sweep.json, its folders models/ and failures/).
bool replaceable_output_name(std::string_view name);

}  // namespace pipediff
