// What an output path names decides how it is written: a regular file is replaced whole, a
// symbolic link's target is written and the link kept, a FIFO or a device is written in place
// and never replaced, a FIFO nobody reads is refused at once. Every FIFO is made by the test.
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "temp_dir.h"

using namespace pipediff;
namespace fs = std::filesystem;

namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::set<std::string> entries(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

std::string error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OutputFile, ASymbolicLinksTargetIsWrittenAndTheLinkKept) {
  TempDir dir;
  fs::create_directory(dir.file("real"));
  // A relative link counts from its own folder, not from the working folder.
  fs::create_symlink("real/report.json", dir.file("link.json"));
  write_output_file(dir.file("link.json"), "first");  // the target made
  EXPECT_TRUE(fs::is_symlink(dir.file("link.json")));
  EXPECT_EQ(contents(dir.file("real/report.json")), "first");
  write_output_file(dir.file("link.json"), "second");  // and replaced
  EXPECT_TRUE(fs::is_symlink(dir.file("link.json")));
  EXPECT_EQ(contents(dir.file("real/report.json")), "second");
  // A chain of links ends at the same file; nothing is left beside either.
  fs::create_symlink("link.json", dir.file("chain.json"));
  write_output_file(dir.file("chain.json"), "third");
  EXPECT_EQ(contents(dir.file("real/report.json")), "third");
  EXPECT_EQ(entries(dir.str()), (std::set<std::string>{"real", "link.json", "chain.json"}));
  EXPECT_EQ(entries(dir.file("real")), (std::set<std::string>{"report.json"}));
}

TEST(OutputFile, AFifoIsWrittenInPlaceAndStaysAFifo) {
  TempDir dir;
  const std::string fifo = dir.file("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::future<std::string> read = std::async(std::launch::async, [&] { return contents(fifo); });
  // The reader opens in its own time: until then a write is refused, so wait for it to be there.
  std::string error;
  for (int attempt = 0; attempt < 200; ++attempt) {
    error = error_of([&] { write_output_file(fifo, "through the pipe"); });
    if (error.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(error, "");
  EXPECT_EQ(read.get(), "through the pipe");
  struct stat info {};
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(entries(dir.str()), (std::set<std::string>{"out.fifo"}));
}

TEST(OutputFile, AFifoNobodyReadsIsRefusedNotWaitedOn) {
  TempDir dir;
  const std::string fifo = dir.file("nobody.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of([&] { write_output_file(fifo, "x"); }),
            fifo + ": is a FIFO that nothing reads; start its reader first");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // Checking it beforehand does not open it: a reader that came later would see an end at once.
  EXPECT_NO_THROW(check_output_path(fifo, "--junit"));
  // A link to it is written through, as the FIFO itself.
  fs::create_symlink(fifo, dir.file("link"));
  EXPECT_NE(error_of([&] { write_output_file(dir.file("link"), "x"); }).find("nothing reads"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(OutputFile, FoldersSocketsAndLinkLoopsAreRefused) {
  TempDir dir;
  fs::create_directory(dir.file("folder"));
  EXPECT_EQ(error_of([&] { write_output_file(dir.file("folder"), "x"); }),
            dir.file("folder") + ": is a folder; name a file to write");
  EXPECT_NE(
      error_of([&] { check_output_path(dir.file("folder") + "/", "-o"); }).find("ends in '/'"),
      std::string::npos);
  fs::create_symlink("loop-b", dir.file("loop-a"));
  fs::create_symlink("loop-a", dir.file("loop-b"));
  for (auto run : {std::function<void()>([&] { write_output_file(dir.file("loop-a"), "x"); }),
                   std::function<void()>([&] { check_output_path(dir.file("loop-a"), "-o"); })}) {
    EXPECT_EQ(error_of(run), dir.file("loop-a") +
                                 ": is a symbolic link loop (Too many levels of symbolic links); "
                                 "point the link at a file");
  }
  const std::string socket_path = dir.file("s");
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  socket_path.copy(address.sun_path, sizeof address.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(error_of([&] { check_output_path(socket_path, "-o"); }),
            socket_path + ": is a socket; name a file to write");
  ::close(fd);
}

TEST(OutputFile, AnEarlierRunsOutputIsRemovedWithItsHalfWrittenCopies) {
  TempDir dir;
  write_output_file(dir.file("junit.xml"), "stale");
  std::ofstream(dir.file("junit.xml.tmp-abc123")) << "half";   // a write killed halfway
  std::ofstream(dir.file("junit.xml.tmp-notmine")) << "keep";  // not a name pipediff makes
  std::ofstream(dir.file("other.xml.tmp-abc123")) << "keep";   // another output's
  EXPECT_TRUE(remove_earlier_output(dir.file("junit.xml")));
  EXPECT_EQ(entries(dir.str()),
            (std::set<std::string>{"junit.xml.tmp-notmine", "other.xml.tmp-abc123"}));
  EXPECT_FALSE(remove_earlier_output(dir.file("junit.xml")));  // nothing there now
  // Through a link: the file it names goes, the link stays.
  write_output_file(dir.file("target.json"), "stale");
  fs::create_symlink("target.json", dir.file("link.json"));
  EXPECT_TRUE(remove_earlier_output(dir.file("link.json")));
  EXPECT_FALSE(fs::exists(dir.file("target.json")));
  EXPECT_TRUE(fs::is_symlink(dir.file("link.json")));
  // A FIFO is no earlier output: it stays.
  ASSERT_EQ(::mkfifo(dir.file("f").c_str(), 0644), 0);
  EXPECT_FALSE(remove_earlier_output(dir.file("f")));
  EXPECT_TRUE(fs::is_fifo(dir.file("f")));
}

TEST(OutputFile, SiblingNamesAreKnownForWhatTheyAre) {
  EXPECT_TRUE(is_sibling_name(unique_sibling_name("cases/a.b", "tmp"), "tmp"));
  EXPECT_TRUE(is_sibling_name("x.old-0a9z8y", "old"));
  EXPECT_FALSE(is_sibling_name("x.old-0a9z8y", "tmp"));
  EXPECT_FALSE(is_sibling_name("x.tmp-ABCDEF", "tmp"));
  EXPECT_FALSE(is_sibling_name("x.tmp-abc", "tmp"));
  EXPECT_FALSE(is_sibling_name("tmp-abcdef", "tmp"));
}

TEST(OutputFolder, ALinkToAFolderIsFollowedAndKept) {
  TempDir dir;
  fs::create_directory(dir.file("real"));
  fs::create_symlink("real", dir.file("out"));
  OutputFolder out(dir.file("out"));
  out.write("report.json", "{}");
  out.commit();
  EXPECT_TRUE(fs::is_symlink(dir.file("out")));
  EXPECT_EQ(contents(dir.file("real/report.json")), "{}");
}

TEST(OutputFolder, AFailedWriteNamesTheFileAsTheUserWillSeeIt) {
  TempDir dir;
  OutputFolder out(dir.file("out"));
  fs::create_directory(out.file("report.json"));  // in the way of the file
  EXPECT_EQ(error_of([&] { out.write("report.json", "{}"); }),
            dir.file("out") + "/report.json: is a folder; name a file to write");
}
