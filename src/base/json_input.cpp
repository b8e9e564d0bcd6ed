// Parsing JSON input with its nesting limited (json_input.h).
#include "base/json_input.h"

#include <algorithm>
#include <vector>

#include "base/error.h"

namespace pipediff {
namespace {

using nlohmann::json;

int line_at(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(end), '\n'));
}

// nlohmann's description without its "[json.exception.x.n] " tag and "parse error at ...: ".
std::string reason_of(const json::exception& e) {
  std::string what = e.what();
  if (const auto tag = what.find("] "); what.starts_with("[json.exception") && tag != what.npos) {
    what.erase(0, tag + 2);
  }
  if (what.starts_with("parse error")) {
    if (const auto reason = what.find(": "); reason != what.npos) what.erase(0, reason + 2);
  }
  return what;
}

// Where a scan of the text is: the key or the element index at each open object or array.
struct Level {
  bool array = false;
  std::size_t index = 0;  // arrays: the element being read
  std::string key;        // objects: the last key read
};

std::string key_path(const std::vector<Level>& levels) {
  constexpr std::size_t shown = 8;
  std::string path;
  for (std::size_t i = 0; i < levels.size() && i < shown; ++i) {
    const Level& level = levels[i];
    if (level.array) {
      path += "[" + std::to_string(level.index) + "]";
    } else {
      path += (path.empty() ? "" : ".") + clipped(level.key, 40);
    }
  }
  if (levels.size() > shown) path += "...";
  return path.empty() ? "the top level" : path;
}

// A scan of the brackets, strings and separators alone (nlohmann checks the rest): fails at the
// first object or array that opens deeper than `max_depth`, naming its line and key path.
void check_depth(std::string_view text, const std::string& file, int max_depth) {
  std::vector<Level> levels;
  std::string string, last_string;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
        last_string = string;
        continue;
      }
      if (string.size() < 64) string += c;
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        string.clear();
        break;
      case ':':
        if (!levels.empty() && !levels.back().array) levels.back().key = last_string;
        break;
      case ',':
        if (!levels.empty() && levels.back().array) ++levels.back().index;
        break;
      case '{':
      case '[':
        if (int(levels.size()) >= max_depth) {
          throw InputError(file, line_at(text, i),
                           "nested deeper than " + std::to_string(max_depth) + " levels at " +
                               key_path(levels) + "; no pipediff file nests that deep");
        }
        levels.push_back({c == '[', 0, {}});
        break;
      case '}':
      case ']':
        if (!levels.empty()) levels.pop_back();
        break;
      default: break;
    }
  }
}

}  // namespace

json parse_json(std::string_view text, const std::string& file, int max_depth) {
  check_depth(text, file, max_depth);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(file, line_at(text, e.byte), "not valid JSON: " + reason_of(e));
  } catch (const json::exception& e) {
    // A number out of range (1e400) and the like: no position, but the file and the reason.
    throw InputError(file, 0, "not valid JSON: " + reason_of(e));
  }
}

std::string json_excerpt(const json& value, std::size_t limit) {
  return clipped(value.dump(-1, ' ', false, json::error_handler_t::replace), limit);
}

}  // namespace pipediff
