// Output folders are all or nothing, and outputs are checked before any work is done.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "temp_dir.h"

using namespace pipediff;
namespace fs = std::filesystem;

namespace {

std::set<std::string> entries(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

std::string contents(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(OutputFolder, NothingAppearsUntilCommitAndNothingIsLeftWithout) {
  TempDir dir;
  const std::string target = dir.file("out");
  {
    OutputFolder out(target);
    write_output_file(out.file("a.png"), "first");
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(entries(dir.file("")).size(), 1u);  // the staging folder beside it
  }  // a failure before commit: the staging folder goes
  EXPECT_TRUE(entries(dir.file("")).empty());
  {
    OutputFolder out(target);
    write_output_file(out.file("a.png"), "first");
    write_output_file(out.file("report.json"), "{}");
    out.commit();
  }
  EXPECT_EQ(entries(target), (std::set<std::string>{"a.png", "report.json"}));
  EXPECT_EQ(entries(dir.file("")), (std::set<std::string>{"out"}));
}

TEST(OutputFolder, ARunReplacesAnEarlierRunWhole) {
  TempDir dir;
  const std::string target = dir.file("out");
  {
    OutputFolder out(target);
    write_output_file(out.file("a.png"), "old");
    write_output_file(out.file("step-01-coverage.png"), "old");
    out.commit();
  }
  {
    OutputFolder out(target);
    write_output_file(out.file("a.png"), "new");
    out.commit();
  }
  EXPECT_EQ(entries(target), (std::set<std::string>{"a.png"}));  // no step left from the old
  EXPECT_EQ(contents(target + "/a.png"), "new");
  EXPECT_EQ(entries(dir.file("")), (std::set<std::string>{"out"}));
}

TEST(OutputFolder, RefusesFilesAndFoldersOfOtherFiles) {
  TempDir dir;
  write_output_file(dir.file("notes.txt"), "mine");
  EXPECT_THROW(OutputFolder(dir.file("notes.txt")), InputError);
  fs::create_directory(dir.file("photos"));
  write_output_file(dir.file("photos/a.png"), "a picture of pipediff's name");
  write_output_file(dir.file("photos/holiday.png"), "mine");
  try {
    OutputFolder out(dir.file("photos"));
    FAIL() << "a folder of other files was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 'holiday.png'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.file("photos")), (std::set<std::string>{"a.png", "holiday.png"}));
  EXPECT_THROW(OutputFolder(""), InputError);
  // Missing parent folders are made.
  OutputFolder deep(dir.file("a/b/c"));
  deep.commit();
  EXPECT_TRUE(fs::is_directory(dir.file("a/b/c")));
}

TEST(OutputFolder, ASweepsFoldersAreReplaceableOnlyBesideItsSweepJson) {
  TempDir dir;
  auto touch = [](const std::string& path) { std::ofstream(path) << "x"; };
  // A user's own models/ folder is not pipediff's, even beside pipediff's files.
  fs::create_directories(dir.file("mine/models"));
  touch(dir.file("mine/summary.txt"));
  EXPECT_THROW(OutputFolder(dir.file("mine")), InputError);
  // An earlier sweep's folder: sweep.json, models/ and failures/ are all replaced.
  fs::create_directories(dir.file("sweep/models"));
  fs::create_directories(dir.file("sweep/failures/case-0001"));
  touch(dir.file("sweep/sweep.json"));
  touch(dir.file("sweep/failures/case-0001/scene.json"));
  OutputFolder again(dir.file("sweep"));
  touch(again.file("sweep.json"));
  again.commit();
  EXPECT_EQ(entries(dir.file("sweep")), (std::set<std::string>{"sweep.json"}));
  // Other folder names are refused even there.
  fs::create_directories(dir.file("sweep/photos"));
  EXPECT_THROW(OutputFolder(dir.file("sweep")), InputError);
}

TEST(OutputFolder, ReplaceableNamesArePipediffsOwn) {
  for (const char* name :
       {"a.png", "b.png", "heatmap.png", "mask.png", "composite.png", "report.json", "report.html",
        "step-01-coverage.png", "step-12-transform.png", "sweep.json", "summary.txt"}) {
    EXPECT_TRUE(replaceable_output_name(name)) << name;
  }
  for (const char* name : {"c.png", "report.txt", "step-1-x.png", "step-01-.pn", "notes.txt",
                           ".hidden", "step-ab-coverage.png"}) {
    EXPECT_FALSE(replaceable_output_name(name)) << name;
  }
}

TEST(OutputPath, IsCheckedBeforeTheWork) {
  TempDir dir;
  EXPECT_THROW(check_output_path("", "-o"), InputError);
  EXPECT_THROW(check_output_path(dir.file(""), "-o"), InputError);  // a folder
  // Missing folders are made, as OutputFolder makes --out's; one that cannot be (a file is in
  // the way) is refused.
  EXPECT_NO_THROW(check_output_path(dir.file("no/such/x.png"), "-o"));
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("no/such")));
  std::ofstream(dir.file("a-file")) << "x";
  EXPECT_THROW(check_output_path(dir.file("a-file/x.png"), "-o"), InputError);
  EXPECT_NO_THROW(check_output_path(dir.file("x.png"), "-o"));
  EXPECT_NO_THROW(check_output_path("relative.png", "-o"));
}

TEST(OutputPath, APngOutputIsNamedPngOrIsStandardOutput) {
  TempDir dir;
  EXPECT_NO_THROW(check_png_output_path(dir.file("x.png"), "-o"));
  EXPECT_NO_THROW(check_png_output_path(dir.file("X.PNG"), "-o"));
  EXPECT_NO_THROW(check_png_output_path("-", "-o"));
  for (const char* name : {"x.jpg", "x.jpeg", "x", "x.png.txt"}) {
    EXPECT_THROW(check_png_output_path(dir.file(name), "-o"), InputError) << name;
  }
  EXPECT_THROW(check_png_output_path("", "-o"), InputError);
}
