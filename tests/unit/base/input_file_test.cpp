// Inputs are opened without blocking and read only when they are regular files: a FIFO, a
// folder or a link loop is refused in one line saying what it is. Every FIFO is made by the test.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "base/input_file.h"
#include "temp_dir.h"

using namespace pipediff;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::string& path) {
  try {
    read_input_file(path, "an OBJ file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputFile, ARegularFileIsReadWholeThroughLinksToo) {
  TempDir dir;
  const std::string bytes("a\0b\nc", 5);
  std::ofstream(dir.file("m.obj"), std::ios::binary) << bytes;
  EXPECT_EQ(read_input_file(dir.file("m.obj"), "an OBJ file"), bytes);
  fs::create_symlink("m.obj", dir.file("link.obj"));
  EXPECT_EQ(read_input_file(dir.file("link.obj"), "an OBJ file"), bytes);
  std::ofstream(dir.file("empty.obj"));
  EXPECT_EQ(read_input_file(dir.file("empty.obj"), "an OBJ file"), "");
  // Larger than one read.
  const std::string big(300000, 'v');
  std::ofstream(dir.file("big.obj")) << big;
  EXPECT_EQ(read_input_file(dir.file("big.obj"), "an OBJ file"), big);
}

TEST(InputFile, AFifoIsRefusedAtOnceNamingWhatItIs) {
  TempDir dir;
  const std::string fifo = dir.file("f.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of(fifo),
            fifo + ": is a FIFO (named pipe), not an OBJ file; give the path of a regular file");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(InputFile, MissingFoldersAndLoopsSayWhatHappened) {
  TempDir dir;
  EXPECT_EQ(error_of(dir.file("none.obj")),
            dir.file("none.obj") + ": no such file; check the path and its spelling");
  EXPECT_EQ(error_of(dir.str()),
            dir.str() + ": is a folder, not an OBJ file; give the path of a regular file");
  fs::create_symlink("b.obj", dir.file("a.obj"));
  fs::create_symlink("a.obj", dir.file("b.obj"));
  EXPECT_EQ(error_of(dir.file("a.obj")),
            dir.file("a.obj") +
                ": is a symbolic link loop (Too many levels of symbolic links); point the link "
                "at a file");
  std::ofstream(dir.file("file")) << "x";
  EXPECT_EQ(error_of(dir.file("file/m.obj")),
            dir.file("file/m.obj") +
                ": a folder on its path is a file; check the path and its "
                "spelling");
}

TEST(InputFile, TheLastLineOfALogIsCutShort) {
  TempDir dir;
  std::ofstream(dir.file("log")) << "first\n" << std::string(1000000, 'x') << "\n\n";
  // Only the log's end is read: a line longer than that is said to be.
  EXPECT_EQ(last_line_of(dir.file("log"), 10), "xxxxxxxxxx... (a line of over 64 KiB)");
  std::ofstream(dir.file("log")) << "first\n" << std::string(1000, 'x') << "\n";
  EXPECT_EQ(last_line_of(dir.file("log"), 30), "xxxxxxx... (1000 bytes in all)");  // 30 in all
  std::ofstream(dir.file("short")) << "one\ntwo\x1b[2J\n";
  EXPECT_EQ(last_line_of(dir.file("short")), "two\\x1B[2J");  // printable
  EXPECT_EQ(last_line_of(dir.file("missing")), "");
}

TEST(Clipped, CutsAtACharactersBoundaryToTheLimitInAll) {
  EXPECT_EQ(clipped("short", 10), "short");
  const std::string long_text(100, 'a');
  EXPECT_EQ(clipped(long_text, 26), "aaaa... (100 bytes in all)");  // 4 + 22: 26 in all
  EXPECT_EQ(clipped(long_text, 26).size(), 26u);
  // "é" is two bytes: a cut inside it goes back to before it.
  EXPECT_EQ(clipped("ab\xC3\xA9" + std::string(30, 'z'), 24), "ab... (34 bytes in all)");
  EXPECT_EQ(cut_at_character("ab\xC3\xA9z", 3), "ab");
}
