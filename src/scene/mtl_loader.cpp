// MTL parsing (newmtl, Kd, Ks, Ns, map_Kd; everything else ignored) and the Wavefront text
// helpers shared with the OBJ loader. Numbers go through std::from_chars so no locale applies.
#include "scene/mtl_loader.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "base/input_file.h"
#include "image/ppm.h"

namespace pipediff {

namespace wavefront {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

// A token quoted in a message, cut short so a garbage line does not flood the terminal.
std::string quote(std::string_view token) {
  constexpr std::size_t limit = 40;
  std::string quoted = "'";
  for (char c : token.substr(0, limit)) quoted += (c >= ' ' && c <= '~') ? c : '?';
  quoted += token.size() > limit ? "...'" : "'";
  return quoted;
}

}  // namespace

std::string_view decode_text(std::string_view bytes, std::string& storage) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
  if (bytes.size() >= 3 && byte(0) == 0xEF && byte(1) == 0xBB && byte(2) == 0xBF) {
    return bytes.substr(3);
  }
  const bool big_endian = bytes.size() >= 2 && byte(0) == 0xFE && byte(1) == 0xFF;
  const bool little_endian = bytes.size() >= 2 && byte(0) == 0xFF && byte(1) == 0xFE;
  if (!big_endian && !little_endian) return bytes;

  storage.clear();
  storage.reserve(bytes.size() / 2);
  const auto unit = [&](std::size_t i) -> char32_t {
    return big_endian ? (char32_t(byte(i)) << 8) | byte(i + 1)
                      : (char32_t(byte(i + 1)) << 8) | byte(i);
  };
  for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
    char32_t c = unit(i);
    if (c >= 0xD800 && c < 0xDC00 && i + 3 < bytes.size()) {
      const char32_t low = unit(i + 2);
      if (low >= 0xDC00 && low < 0xE000) {
        c = 0x10000 + ((c - 0xD800) << 10) + (low - 0xDC00);
        i += 2;
      }
    }
    append_utf8(storage, c);
  }
  return storage;
}

std::string_view StatementReader::take_line() {
  const std::size_t end = text_.find('\n', pos_);
  std::string_view line;
  if (end == std::string_view::npos) {
    line = text_.substr(pos_);
    pos_ = text_.size();
  } else {
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
  }
  ++next_line_;
  return line;
}

bool StatementReader::next() {
  while (pos_ < text_.size()) {
    line_ = next_line_;
    std::string_view line = trim(take_line());
    if (!line.empty() && line.back() == '\\') {
      // A trailing backslash continues the statement on the next line.
      joined_.assign(line.substr(0, line.size() - 1));
      bool more = true;
      while (more && pos_ < text_.size()) {
        std::string_view next_line = trim(take_line());
        more = !next_line.empty() && next_line.back() == '\\';
        if (more) next_line.remove_suffix(1);
        joined_ += ' ';
        joined_ += next_line;
      }
      line = trim(joined_);
    }
    if (line.empty() || line.front() == '#') continue;
    statement_ = line;
    return true;
  }
  return false;
}

std::string_view trim(std::string_view text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && is_space(text[begin])) ++begin;
  while (end > begin && is_space(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

std::string_view next_token(std::string_view& rest) {
  std::size_t begin = 0;
  while (begin < rest.size() && is_space(rest[begin])) ++begin;
  std::size_t end = begin;
  while (end < rest.size() && !is_space(rest[end])) ++end;
  const std::string_view token = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return token;
}

float parse_float(std::string_view token, const std::string& file, int line, std::string_view what,
                  bool* warned_trailing) {
  std::string_view digits = token;
  // from_chars refuses a leading '+', which exporters do write.
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ec == std::errc::invalid_argument || digits.empty() || (ptr != end && !warned_trailing)) {
    throw InputError(file, line,
                     quote(token) + " is not a number (" + std::string(what) +
                         "); write a decimal number such as 1.5 or -2e-3");
  }
  if (ptr != end && !*warned_trailing) {
    // Real exporters write things like `3.1+e2`; other readers take the leading number too.
    *warned_trailing = true;
    warn(file + ":" + std::to_string(line) + ": " + quote(token) + " read as " +
         std::string(digits.data(), ptr) + ", ignoring " + quote(std::string_view(ptr, end - ptr)) +
         " (later such numbers in this file too, without a further warning)");
  }
  if (ec == std::errc::result_out_of_range || std::abs(value) > double(FLT_MAX)) {
    throw InputError(file, line,
                     quote(token) + " is out of range for a float (" + std::string(what) +
                         "); check the exporter's output");
  }
  if (!std::isfinite(value)) {
    throw InputError(file, line,
                     quote(token) + " is NaN or infinite (" + std::string(what) +
                         "); every value must be a finite number");
  }
  return float(value);
}

void reject_binary(std::string_view text, const std::string& file, std::string_view kind) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return;
  const int line = 1 + int(std::count(text.begin(), text.begin() + nul, '\n'));
  throw InputError(file, line,
                   "holds binary data (a NUL byte at offset " + std::to_string(nul) + "); " +
                       std::string(kind) + " is text: is this the right file?");
}

std::string resolve_path(std::string_view file_name, const std::string& base_dir) {
  std::string name(file_name);
  for (char& c : name) {
    if (c == '\\') c = '/';
  }
  std::filesystem::path path(name);
  if (path.is_relative() && !base_dir.empty()) path = std::filesystem::path(base_dir) / path;
  return path.lexically_normal().string();
}

}  // namespace wavefront

namespace {

using wavefront::next_token;
using wavefront::parse_float;
using wavefront::trim;

bool is_number(std::string_view token) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return !token.empty() && ec == std::errc() && ptr == token.data() + token.size();
}

// map_* options come before the file name: `-o u [v [w]]`, `-s ...`, `-t ...` take one to
// three numbers, `-mm base gain` two, every other option (-bm, -blendu, -clamp, ...) one value.
// The options of a texture statement that pipediff follows; the others are skipped.
struct TextureOptions {
  bool clamp = false;  // -clamp on
};

// Reads the options before a map statement's file name off `rest`, leaving the name.
TextureOptions read_texture_options(std::string_view& rest) {
  TextureOptions options;
  for (;;) {
    rest = trim(rest);
    std::string_view after = rest;
    const std::string_view option = next_token(after);
    // A file name rarely starts with '-'; a negative number is a stray value, not an option.
    if (option.size() < 2 || option[0] != '-' || is_number(option)) return options;
    int required = 1, allowed = 1;
    if (option == "-o" || option == "-s" || option == "-t") allowed = 3;
    if (option == "-mm") required = allowed = 2;
    for (int i = 0; i < allowed; ++i) {
      std::string_view lookahead = after;
      const std::string_view value = next_token(lookahead);
      if (value.empty() || (i >= required && !is_number(value))) break;
      if (option == "-clamp") options.clamp = value == "on";
      after = lookahead;
    }
    rest = after;
  }
}

class MtlParser {
 public:
  MtlParser(const std::string& name, const std::string& base_dir, Scene& scene,
            std::unordered_map<std::string, int>& materials_by_name)
      : name_(name), base_dir_(base_dir), scene_(scene), materials_by_name_(materials_by_name) {}

  void parse(std::string_view text) {
    std::string decoded;
    const std::string_view decoded_text = wavefront::decode_text(text, decoded);
    wavefront::reject_binary(decoded_text, name_, "an MTL file");
    wavefront::StatementReader reader(decoded_text);
    while (reader.next()) {
      line_ = reader.line();
      std::string_view rest = reader.statement();
      const std::string_view keyword = next_token(rest);
      if (keyword == "newmtl") {
        begin_material(trim(rest));
      } else if (keyword == "Kd" || keyword == "Ks" || keyword == "Ns" || keyword == "map_Kd") {
        if (current_ < 0) {
          warn_before_newmtl(keyword);
        } else if (keyword == "Kd") {
          read_colour(rest, keyword, scene_.materials[current_].diffuse);
        } else if (keyword == "Ks") {
          read_colour(rest, keyword, scene_.materials[current_].specular);
        } else if (keyword == "Ns") {
          read_shininess(rest);
        } else {
          read_diffuse_texture(rest);
        }
      }
      // Ka, Ke, Ni, d, Tr, Tf, illum, map_Ks, bump, ...: the notes' lighting has no use for them.
    }
  }

 private:
  // A number of this file's current line; see wavefront::parse_float.
  float number(std::string_view token, std::string_view what) {
    return wavefront::parse_float(token, name_, line_, what, &warned_trailing_text_);
  }

  std::string where() const { return name_ + ":" + std::to_string(line_); }

  void begin_material(std::string_view material_name) {
    // An empty name is kept as a name: Blender writes `newmtl ` and then `usemtl ` for it.
    Material material;
    material.name = std::string(material_name);
    current_ = int(scene_.materials.size());
    auto [it, inserted] = materials_by_name_.try_emplace(material.name, current_);
    if (!inserted) {
      warn(where() + ": material '" + material.name +
           "' is defined again; the later definition is used");
      it->second = current_;
    }
    scene_.materials.push_back(std::move(material));
  }

  void warn_before_newmtl(std::string_view keyword) {
    if (warned_before_newmtl_) return;
    warned_before_newmtl_ = true;
    warn(where() + ": '" + std::string(keyword) +
         "' before any newmtl belongs to no material; it is ignored");
  }

  void read_colour(std::string_view rest, std::string_view keyword, glm::vec3& colour) {
    std::string_view values[4];
    int count = 0;
    for (std::string_view token = next_token(rest); !token.empty() && token[0] != '#';
         token = next_token(rest)) {
      if (count < 4) values[count] = token;
      ++count;
    }
    if (count > 0 && (values[0] == "spectral" || values[0] == "xyz")) {
      warn(where() + ": '" + std::string(keyword) + " " + std::string(values[0]) +
           "' is not supported; the colour stays at its default");
      return;
    }
    if (count != 1 && count != 3) {
      throw InputError(name_, line_,
                       std::string(keyword) + " needs 3 numbers (r g b), found " +
                           std::to_string(count) + "; write e.g. `" + std::string(keyword) +
                           " 0.8 0.8 0.8`");
    }
    const std::string what = std::string(keyword) + " colour";
    const float r = number(values[0], what);
    // One number means grey: the MTL format lets g and b default to r.
    colour =
        count == 1 ? glm::vec3(r) : glm::vec3(r, number(values[1], what), number(values[2], what));
  }

  void read_shininess(std::string_view rest) {
    const std::string_view token = next_token(rest);
    const std::string_view extra = next_token(rest);
    if (token.empty() || (!extra.empty() && extra[0] != '#')) {
      throw InputError(name_, line_, "Ns needs one number (the specular exponent), e.g. `Ns 32`");
    }
    scene_.materials[current_].shininess = number(token, "Ns exponent");
  }

  void read_diffuse_texture(std::string_view rest) {
    Material& material = scene_.materials[current_];
    material.clamp_texture = read_texture_options(rest).clamp;
    const std::string_view file_name = trim(rest);
    if (file_name.empty()) {
      warn(where() + ": map_Kd of material '" + material.name +
           "' names no file; the material renders without a texture");
      return;
    }
    std::string path = wavefront::resolve_path(file_name, base_dir_);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      // Exporters often write absolute paths from another machine: try the MTL's own folder.
      const std::string beside =
          wavefront::resolve_path(std::filesystem::path(path).filename().string(), base_dir_);
      if (beside != path && std::filesystem::is_regular_file(beside, ec)) {
        warn(where() + ": texture '" + path + "' does not exist; using '" + beside +
             "' from the MTL's folder instead");
        path = beside;
      }
    }
    for (std::size_t i = 0; i < scene_.textures.size(); ++i) {
      if (scene_.textures[i].path == path) {
        material.diffuse_texture = int(i);
        return;
      }
    }
    try {
      Texture texture{path, load_image(path)};
      material.diffuse_texture = int(scene_.textures.size());
      scene_.textures.push_back(std::move(texture));
    } catch (const InputError& error) {
      warn(where() + ": texture of material '" + material.name + "' cannot be loaded (" +
           error.what() + "); the material renders without it");
    }
  }

  bool warned_trailing_text_ = false;
  const std::string& name_;
  const std::string& base_dir_;
  Scene& scene_;
  std::unordered_map<std::string, int>& materials_by_name_;
  int line_ = 0;
  int current_ = -1;  // index in scene_.materials of the material being defined
  bool warned_before_newmtl_ = false;
};

}  // namespace

void load_mtl_from_string(std::string_view text, const std::string& name,
                          const std::string& base_dir, Scene& scene,
                          std::unordered_map<std::string, int>& materials_by_name) {
  MtlParser(name, base_dir, scene, materials_by_name).parse(text);
}

void load_mtl(const std::string& path, Scene& scene,
              std::unordered_map<std::string, int>& materials_by_name) {
  const std::string text = read_input_file(path, "an MTL file");
  load_mtl_from_string(text, path, std::filesystem::path(path).parent_path().string(), scene,
                       materials_by_name);
}

}  // namespace pipediff
