// Reading files and decoding their text.
#include "text.h"

#include <fstream>
#include <sstream>

#include "failure.h"

namespace gl33 {
namespace {

void put_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += {char(0xC0 | (c >> 6)), char(0x80 | (c & 0x3F))};
  } else if (c < 0x10000) {
    out += {char(0xE0 | (c >> 12)), char(0x80 | ((c >> 6) & 0x3F)), char(0x80 | (c & 0x3F))};
  } else {
    out += {char(0xF0 | (c >> 18)), char(0x80 | ((c >> 12) & 0x3F)), char(0x80 | ((c >> 6) & 0x3F)),
            char(0x80 | (c & 0x3F))};
  }
}

// The 16-bit units after the byte-order mark; a surrogate pair is one character, a lone
// surrogate is kept as it is.
std::string from_utf16(const std::string& bytes, bool big_endian) {
  std::u16string units;
  for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
    const unsigned char first = bytes[i], second = bytes[i + 1];
    units.push_back(big_endian ? char16_t(first << 8 | second) : char16_t(second << 8 | first));
  }
  std::string out;
  for (std::size_t k = 0; k < units.size(); ++k) {
    char32_t c = units[k];
    const bool pair = c >= 0xD800 && c < 0xDC00 && k + 1 < units.size() && units[k + 1] >= 0xDC00 &&
                      units[k + 1] < 0xE000;
    if (pair) c = 0x10000 + ((c - 0xD800) << 10) + (units[++k] - 0xDC00);
    put_utf8(out, c);
  }
  return out;
}

}  // namespace

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  if (in) bytes << in.rdbuf();
  if (!in || in.bad()) throw Failure(path + ": cannot be read");
  return bytes.str();
}

std::string as_utf8(const std::string& bytes) {
  const std::string_view head(bytes.data(), std::min<std::size_t>(bytes.size(), 3));
  if (head == "\xEF\xBB\xBF") return bytes.substr(3);
  if (head.substr(0, 2) == "\xFE\xFF") return from_utf16(bytes, true);
  if (head.substr(0, 2) == "\xFF\xFE") return from_utf16(bytes, false);
  return bytes;
}

std::string as_export_text(std::string_view bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < bytes.size()) {
    const unsigned char lead = bytes[i];
    const int extra = lead >= 0xF0 ? 3 : lead >= 0xE0 ? 2 : lead >= 0xC0 ? 1 : 0;
    char32_t c = extra == 0 ? lead : lead & (0x3F >> extra);
    bool good = lead < 0x80 || (lead >= 0xC2 && lead <= 0xF4);
    for (int k = 1; good && k <= extra; ++k) {
      good = i + k < bytes.size() && ((unsigned char)bytes[i + k] >> 6) == 2;
      if (good) c = (c << 6) | ((unsigned char)bytes[i + k] & 0x3F);
    }
    const char32_t least[] = {0, 0x80, 0x800, 0x10000};
    good = good && c >= least[extra] && !(c >= 0xD800 && c <= 0xDFFF) && c <= 0x10FFFF;
    put_utf8(out, good ? c : char32_t(lead));
    i += good ? extra + 1 : 1;
  }
  return out;
}

}  // namespace gl33
