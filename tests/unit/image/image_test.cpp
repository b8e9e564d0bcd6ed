// Tests of image loading and saving: PPM P3/P6 (comments, maxvals, 2-byte samples), PNG round
// trips (and our PNGs read by a decoder of python3's own, png_pixels.py), JPEG, and the errors
// for missing, damaged and absurd files.
// Expected 8-bit values are worked out by hand as round(v * 255 / maxval) in the comments.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.h"
#include "image/image.h"
#include "image/png_encoder.h"
#include "image/ppm.h"
#include "temp_dir.h"

namespace pipediff {
namespace {

namespace fs = std::filesystem;

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

Rgba8 rgb(int r, int g, int b) { return {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b), 255}; }

// Runs `load` and checks that it throws InputError whose message names `file`.
template <typename Load>
InputError expect_input_error(Load load, const std::string& file) {
  try {
    load();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file);
    EXPECT_NE(std::string(error.what()).find(file), std::string::npos) << error.what();
    return error;
  } catch (const std::exception& other) {
    ADD_FAILURE() << "expected InputError, got: " << other.what();
    return InputError("");
  }
  ADD_FAILURE() << "expected InputError for " << file << ", nothing was thrown";
  return InputError("");
}

// --- PPM P3 ---------------------------------------------------------------------------------

TEST(PpmTest, P3WithCommentsInHeaderAndBody) {
  const std::string text =
      "P3\n"
      "# made by hand\n"
      "2 # width\n"
      "# between width and height\n"
      "2\n"
      "255  # maxval\n"
      "255 0 0   0 128 255\n"
      "# a comment between rows\n"
      "1 2 3 # trailing\n"
      "250 251 252\n";
  const Image image = read_ppm_from_memory(text, "hand.ppm");
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  // Row 0 is the first row of the file (top-left origin).
  EXPECT_EQ(image.at(0, 0), rgb(255, 0, 0));
  EXPECT_EQ(image.at(1, 0), rgb(0, 128, 255));
  EXPECT_EQ(image.at(0, 1), rgb(1, 2, 3));
  EXPECT_EQ(image.at(1, 1), rgb(250, 251, 252));
}

TEST(PpmTest, P3MaxvalOneScalesToFullRange) {
  // v * 255 / 1: 0 -> 0, 1 -> 255.
  const Image image = read_ppm_from_memory("P3 1 2 1\n1 0 1\n0 1 0\n", "bits.ppm");
  ASSERT_EQ(image.width, 1);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.at(0, 0), rgb(255, 0, 255));
  EXPECT_EQ(image.at(0, 1), rgb(0, 255, 0));
}

TEST(PpmTest, P3Maxval1000RoundsToNearest) {
  // 500 * 255 / 1000 = 127.5 -> 128; 2 -> 0.51 -> 1; 1 -> 0.255 -> 0;
  // 998 -> 254.49 -> 254; 999 -> 254.745 -> 255; 1000 -> 255.
  const Image image = read_ppm_from_memory("P3\n2 1\n1000\n500 2 1\n998 999 1000\n", "k.ppm");
  EXPECT_EQ(image.at(0, 0), rgb(128, 1, 0));
  EXPECT_EQ(image.at(1, 0), rgb(254, 255, 255));
}

TEST(PpmTest, P3SampleAboveMaxvalNamesItsLine) {
  const InputError error = expect_input_error(
      [] { read_ppm_from_memory("P3\n1 2\n100\n1 2 3\n4 101 6\n", "big.ppm"); }, "big.ppm");
  EXPECT_EQ(error.line(), 5);
  EXPECT_NE(std::string(error.what()).find("101"), std::string::npos) << error.what();
}

TEST(PpmTest, P3TruncatedNamesTheLastLine) {
  const InputError error = expect_input_error(
      [] { read_ppm_from_memory("P3\n2 2\n255\n1 2 3 4 5 6\n7 8 9 10 11\n", "short.ppm"); },
      "short.ppm");
  EXPECT_EQ(error.line(), 5);  // the file ends after line 5 ("7 8 9 10 11" plus its newline)
  EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
}

TEST(PpmTest, P3LetterInBodyNamesItsLine) {
  const InputError error = expect_input_error(
      [] { read_ppm_from_memory("P3\n1 1\n255\n1\n2\nx\n", "letter.ppm"); }, "letter.ppm");
  EXPECT_EQ(error.line(), 6);
}

// --- PPM P6 ---------------------------------------------------------------------------------

TEST(PpmTest, P6Maxval255) {
  std::string bytes = "P6\n# binary\n2 1\n255\n";
  bytes += std::string("\x00\x7f\xff\x10\x20\x30", 6);
  const Image image = read_ppm_from_memory(bytes, "p6.ppm");
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 1);
  EXPECT_EQ(image.at(0, 0), rgb(0, 127, 255));
  EXPECT_EQ(image.at(1, 0), rgb(16, 32, 48));
}

TEST(PpmTest, P6Maxval65535UsesTwoBigEndianBytes) {
  // 0x0000 -> 0; 0xFFFF -> 255; 0x8000 = 32768 -> 127.502 -> 128; 0x7FFF = 32767 -> 127.498
  // -> 127; 0x0080 = 128 -> 0.498 -> 0; 0x0081 = 129 -> 0.502 -> 1.
  std::string bytes = "P6 2 1 65535\n";
  bytes += std::string("\x00\x00\xff\xff\x80\x00\x7f\xff\x00\x80\x00\x81", 12);
  const Image image = read_ppm_from_memory(bytes, "deep.ppm");
  EXPECT_EQ(image.at(0, 0), rgb(0, 255, 128));
  EXPECT_EQ(image.at(1, 0), rgb(127, 0, 1));
}

TEST(PpmTest, P6Maxval1000UsesTwoBytes) {
  // maxval > 255: two bytes. 0x01F4 = 500 -> 127.5 -> 128; 0x03E8 = 1000 -> 255; 0x0002 -> 1.
  std::string bytes = "P6\n1 1\n1000\n";
  bytes += std::string("\x01\xf4\x03\xe8\x00\x02", 6);
  const Image image = read_ppm_from_memory(bytes, "k6.ppm");
  EXPECT_EQ(image.at(0, 0), rgb(128, 255, 1));
}

TEST(PpmTest, P6TruncatedThrows) {
  std::string bytes = "P6\n2 2\n255\n";
  bytes += std::string(11, '\x01');  // 12 bytes are needed
  const InputError error =
      expect_input_error([&] { read_ppm_from_memory(bytes, "cut.ppm"); }, "cut.ppm");
  EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
}

TEST(PpmTest, P6SampleAboveMaxvalThrows) {
  std::string bytes = "P6 1 1 100\n";
  bytes += std::string("\x01\x65\x02", 3);  // 0x65 = 101 > 100
  expect_input_error([&] { read_ppm_from_memory(bytes, "over.ppm"); }, "over.ppm");
}

// --- PPM header errors ----------------------------------------------------------------------

TEST(PpmTest, MalformedHeadersThrowNamingTheFile) {
  const char* cases[] = {
      "P5\n1 1\n255\n\x01",        // PGM, not PPM
      "XX\n1 1\n255\n",            // bad magic
      "P3",                        // no size at all
      "P3\n0 1\n255\n",            // zero width
      "P3\n1 -2\n255\n",           // negative height
      "P3\n1 1\n0\n1 1 1\n",       // maxval 0
      "P3\n1 1\n70000\n1 1 1\n",   // maxval > 65535
      "P3\n20000 2\n255\n",        // absurd width
      "P6\n2 99999999999\n255\n",  // absurd height
      "P36 1 1 255\n",             // magic run into a number
  };
  for (const char* text : cases) {
    SCOPED_TRACE(text);
    expect_input_error([&] { read_ppm_from_memory(text, "bad.ppm"); }, "bad.ppm");
  }
}

TEST(PpmTest, HeaderErrorsNameTheHeaderLine) {
  const InputError error =
      expect_input_error([] { read_ppm_from_memory("P3\n# c\n4 4\n0\n", "m.ppm"); }, "m.ppm");
  EXPECT_EQ(error.line(), 4);
}

// --- load_image from files ------------------------------------------------------------------

TEST(LoadImageTest, PpmIsRecognisedByMagicNotExtension) {
  TempDir dir;
  const std::string path = dir.file("really_a_ppm.png");
  write_file(path, "P3 1 1 255 10 20 30\n");
  const Image image = load_image(path);
  ASSERT_EQ(image.width, 1);
  EXPECT_EQ(image.at(0, 0), rgb(10, 20, 30));
  EXPECT_EQ(read_ppm(path).at(0, 0), rgb(10, 20, 30));
}

TEST(LoadImageTest, PngRoundTrip) {
  TempDir dir;
  Image image(3, 2);
  image.at(0, 0) = {255, 0, 0, 255};
  image.at(1, 0) = {0, 255, 0, 128};
  image.at(2, 0) = {0, 0, 255, 0};
  image.at(0, 1) = {1, 2, 3, 4};
  image.at(1, 1) = {250, 251, 252, 253};
  image.at(2, 1) = {128, 64, 32, 255};
  const std::string path = dir.file("round.png");
  save_png(path, image);
  const Image loaded = load_image(path);
  ASSERT_EQ(loaded.width, 3);
  ASSERT_EQ(loaded.height, 2);
  EXPECT_EQ(loaded.pixels, image.pixels);

  // Saving again replaces the file and leaves no temporary file beside it.
  image.at(0, 0) = {9, 9, 9, 255};
  save_png(path, image);
  EXPECT_EQ(load_image(path).at(0, 0), (Rgba8{9, 9, 9, 255}));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "round.png");
  }
  EXPECT_EQ(files, 1);
}

// The encoder's files are valid PNG to a decoder that shares no code with libpng: python3's
// zlib and png_pixels.py's own unfiltering, which checks every CRC and the Adler-32 too.
TEST(SavePngTest, AnIndependentDecoderReadsTheSamePixels) {
  TempDir dir;
  // An odd size, smooth ramps, noise and every alpha: each row filter and byte value matters.
  Image image(257, 131);
  std::uint32_t noise = 12345;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      noise = noise * 1664525u + 1013904223u;
      image.at(x, y) = {std::uint8_t(x), std::uint8_t(y * 2 + x / 16), std::uint8_t(noise >> 24),
                        std::uint8_t(x + y)};
    }
  }
  const std::string png = dir.file("ours.png"), raw = dir.file("ours.rgba");
  save_png(png, image);
  const std::string command = "python3 " + std::string(PIPEDIFF_SOURCE_DIR) +
                              "/tests/unit/image/png_pixels.py " + png + " " + raw + " >/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(raw, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), image.pixels.size() * 4);
  EXPECT_EQ(std::memcmp(bytes.data(), image.pixels.data(), bytes.size()), 0);
  EXPECT_EQ(load_image(png).pixels, image.pixels);  // and libpng agrees
}

// A view saves the pixels it names, a frame's own vector without a copy; a view whose pixel
// count does not match its size is refused, naming the file.
TEST(SavePngTest, ViewsAndTheirChecks) {
  TempDir dir;
  const std::vector<Rgba8> pixels = {{1, 2, 3, 4},     {5, 6, 7, 8},     {9, 10, 11, 12},
                                     {13, 14, 15, 16}, {17, 18, 19, 20}, {21, 22, 23, 24}};
  const std::string path = dir.file("view.png");
  save_png(path, ImageView(3, 2, pixels));
  const Image loaded = load_image(path);
  EXPECT_EQ(loaded.width, 3);
  EXPECT_EQ(loaded.pixels, pixels);
  expect_input_error([&] { save_png(dir.file("short.png"), ImageView(4, 2, pixels)); },
                     dir.file("short.png"));
  expect_input_error([&] { encode_png(ImageView(), "empty.png"); }, "empty.png");
  EXPECT_FALSE(fs::exists(dir.file("short.png")));
}

TEST(LoadImageTest, SizesComeFromTheHeaderAlone) {
  TempDir dir;
  save_png(dir.file("wide.png"), Image(7, 3));
  const ImageSize png = read_image_size(dir.file("wide.png"));
  EXPECT_EQ(png.width, 7);
  EXPECT_EQ(png.height, 3);
  // A PPM whose pixels are missing altogether: its header still says its size.
  write_file(dir.file("header.ppm"), "P6\n5 4\n255\n");
  const ImageSize ppm = read_image_size(dir.file("header.ppm"));
  EXPECT_EQ(ppm.width, 5);
  EXPECT_EQ(ppm.height, 4);
  EXPECT_THROW(load_image(dir.file("header.ppm")), InputError);
  write_file(dir.file("huge.ppm"), "P6\n20000 4\n255\n");
  EXPECT_THROW(read_image_size(dir.file("huge.ppm")), InputError);
}

TEST(LoadImageTest, SavePngIntoMissingFolderThrows) {
  TempDir dir;
  const std::string path = dir.file("no_such_folder/out.png");
  expect_input_error([&] { save_png(path, Image(2, 2)); }, path);
  EXPECT_FALSE(fs::exists(dir.path() / "no_such_folder"));
}

TEST(LoadImageTest, SavePngOverADirectoryThrowsAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir.file("a_folder");
  fs::create_directory(path);
  expect_input_error([&] { save_png(path, Image(2, 2)); }, path);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);  // just the folder
}

TEST(LoadImageTest, JpegThroughLibjpegTurbo) {
  // 249x250 as reported by ImageMagick (`identify SpiderTex.jpg`) and by `file` from the JPEG
  // header; pixels (0, 0) = (53, 45, 26) and (100, 100) = (240, 227, 174) from
  // `convert SpiderTex.jpg -crop 1x1+X+Y txt:`, which decodes with libjpeg-turbo too.
  const Image image = load_image("/usr/share/assimp/models/OBJ/SpiderTex.jpg");
  ASSERT_EQ(image.width, 249);
  ASSERT_EQ(image.height, 250);
  EXPECT_EQ(image.at(0, 0), (Rgba8{53, 45, 26, 255}));
  EXPECT_EQ(image.at(100, 100), (Rgba8{240, 227, 174, 255}));
}

TEST(LoadImageTest, MissingFileThrows) {
  TempDir dir;
  const std::string path = dir.file("nothing_here.png");
  const InputError error = expect_input_error([&] { load_image(path); }, path);
  EXPECT_EQ(error.line(), 0);
}

TEST(LoadImageTest, DirectoryThrows) {
  TempDir dir;
  const InputError error =
      expect_input_error([&] { load_image(dir.path().string()); }, dir.path().string());
  EXPECT_NE(std::string(error.what()).find("is a folder, not an image"), std::string::npos)
      << error.what();
}

TEST(LoadImageTest, EmptyFileThrows) {
  TempDir dir;
  const std::string path = dir.file("empty.png");
  write_file(path, "");
  expect_input_error([&] { load_image(path); }, path);
}

TEST(LoadImageTest, TruncatedP6FileThrows) {
  TempDir dir;
  const std::string path = dir.file("cut.ppm");
  write_file(path, "P6\n4 4\n255\n" + std::string(47, '\x10'));  // 48 bytes needed
  expect_input_error([&] { load_image(path); }, path);
}

TEST(LoadImageTest, BadMagicThrows) {
  TempDir dir;
  const std::string path = dir.file("text.png");
  write_file(path, "this is not an image\n");
  expect_input_error([&] { load_image(path); }, path);
}

TEST(LoadImageTest, AbsurdSizeThrows) {
  TempDir dir;
  const std::string ppm = dir.file("huge.ppm");
  write_file(ppm, "P6\n100000 100000\n255\n");
  expect_input_error([&] { load_image(ppm); }, ppm);

  // A valid PNG of 20000x1 is refused for its width; patched to claim 20000x20000 (the height
  // in the IHDR chunk at byte 20) it is refused before any decoding.
  const std::string png = dir.file("huge.png");
  save_png(png, Image(20000, 1));
  const InputError wide = expect_input_error([&] { load_image(png); }, png);
  EXPECT_NE(std::string(wide.what()).find("20000x1"), std::string::npos) << wide.what();
  std::string bytes;
  {
    std::ifstream in(png, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(bytes.size(), 24u);
  bytes[20] = 0;
  bytes[21] = 0;
  bytes[22] = char(0x4e);  // 0x4e20 = 20000
  bytes[23] = char(0x20);
  write_file(png, bytes);
  const InputError error = expect_input_error([&] { load_image(png); }, png);
  EXPECT_NE(std::string(error.what()).find("20000x20000"), std::string::npos) << error.what();
}

TEST(LoadImageTest, TruncatedPngThrows) {
  TempDir dir;
  const std::string path = dir.file("cut.png");
  Image image(64, 64);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = {std::uint8_t(i * 7), std::uint8_t(i * 13), std::uint8_t(i), 255};
  }
  save_png(path, image);
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  expect_input_error([&] { load_image(path); }, path);
}

}  // namespace
}  // namespace pipediff
