// Escaping and data: URIs for the HTML pages.
#include "compare/html_text.h"

#include "base/input_file.h"

namespace pipediff {

std::string base64(std::string_view bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned a = (unsigned char)bytes[i];
    const unsigned b = i + 1 < bytes.size() ? (unsigned char)bytes[i + 1] : 0;
    const unsigned c = i + 2 < bytes.size() ? (unsigned char)bytes[i + 2] : 0;
    const unsigned n = a << 16 | b << 8 | c;
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

std::string escape_html(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string png_data_uri(const std::string& path) {
  return "data:image/png;base64," + base64(read_input_file(path, "an image"));
}

}  // namespace pipediff
