// The OBJ reader: the file read whole, decoded to UTF-8, walked statement by statement.
#include "obj_file.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include "failure.h"
#include "polygon.h"
#include "text.h"

namespace gl33 {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// The next word of `rest`, which moves past it; empty at the end.
std::string_view word(std::string_view& rest) {
  std::size_t begin = 0;
  while (begin < rest.size() && is_blank(rest[begin])) ++begin;
  std::size_t end = begin;
  while (end < rest.size() && !is_blank(rest[end])) ++end;
  const std::string_view w = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return w;
}

class ObjReader {
 public:
  ObjReader(std::string path, ObjMesh& mesh) : path_(std::move(path)), mesh_(mesh) {}

  void read(std::string_view text) {
    std::size_t at = 0;
    int next_line = 1;
    auto take_line = [&]() {
      const std::size_t end = text.find('\n', at);
      const std::string_view line =
          text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
      at = end == std::string_view::npos ? text.size() : end + 1;
      ++next_line;
      return trimmed(line);
    };
    std::string joined;
    while (at < text.size()) {
      line_ = next_line;
      std::string_view statement = take_line();
      if (!statement.empty() && statement.back() == '\\') {
        // A backslash at the end of a line carries the statement on to the next.
        joined.assign(statement.substr(0, statement.size() - 1));
        bool more = true;
        while (more && at < text.size()) {
          std::string_view next = take_line();
          more = !next.empty() && next.back() == '\\';
          if (more) next.remove_suffix(1);
          joined.append(" ").append(next);
        }
        statement = trimmed(joined);
      }
      if (statement.empty() || statement.front() == '#') continue;
      const std::string_view keyword = word(statement);
      // o, g, s, mtllib and the rest do not change what is drawn here.
      for (const auto& [name, read] : statements) {
        if (keyword == name) (this->*read)(statement);
      }
    }
    if (!any_colour_) mesh_.colours.clear();
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Failure(path_ + ":" + std::to_string(line_) + ": " + what);
  }

  // The numbers of a statement, up to a `# comment`.
  std::vector<float> numbers(std::string_view rest) const {
    std::vector<float> out;
    for (std::string_view w = word(rest); !w.empty() && w.front() != '#'; w = word(rest)) {
      if (w.size() > 1 && w[0] == '+' && w[1] != '-') w.remove_prefix(1);
      double value = 0.0;
      // A number with other characters after it (`3.1+e2`) counts as the number they follow.
      const auto read = std::from_chars(w.data(), w.data() + w.size(), value);
      if (read.ec != std::errc() || !std::isfinite(float(value)))
        fail(std::string(w) + " is not a finite number");
      out.push_back(float(value));
    }
    return out;
  }

  void vertex(std::string_view rest) {
    const std::vector<float> n = numbers(rest);
    if (n.size() != 3 && n.size() != 4 && n.size() != 6) fail("v takes 3, 4 or 6 numbers");
    mesh_.positions.emplace_back(n[0], n[1], n[2]);
    mesh_.colours.push_back(n.size() == 6 ? glm::vec3(n[3], n[4], n[5]) : glm::vec3(1.0f));
    any_colour_ = any_colour_ || n.size() == 6;
  }

  void texture_coordinate(std::string_view rest) {
    const std::vector<float> n = numbers(rest);
    if (n.empty() || n.size() > 3) fail("vt takes 1 to 3 numbers");
    mesh_.uvs.emplace_back(n[0], n.size() >= 2 ? n[1] : 0.0f);
  }

  // Made unit length in double, so that large components do not overflow; a normal of no
  // direction leaves the corners that name it without one.
  void normal(std::string_view rest) {
    const std::vector<float> n = numbers(rest);
    if (n.size() != 3) fail("vn takes 3 numbers");
    const double x = n[0], y = n[1], z = n[2];
    const double length = std::sqrt(x * x + y * y + z * z);
    if (!(length > 0.0) || !std::isfinite(length)) {
      normal_of_vn_.push_back(-1);
      return;
    }
    normal_of_vn_.push_back(int(mesh_.normals.size()));
    mesh_.normals.emplace_back(float(x / length), float(y / length), float(z / length));
  }

  // 1 is the first element, -1 the last one defined above this line.
  int index(std::string_view w, std::size_t count) const {
    if (w.size() > 1 && w[0] == '+' && w[1] != '-') w.remove_prefix(1);
    long long i = 0;
    const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), i);
    const long long resolved = i > 0 ? i - 1 : (long long)count + i;
    if (error != std::errc() || end != w.data() + w.size() || i == 0 || resolved < 0 ||
        resolved >= (long long)count) {
      fail("index '" + std::string(w) + "' is out of range or not a whole number");
    }
    return int(resolved);
  }

  // v, v/vt, v//vn or v/vt/vn.
  ObjCorner corner(std::string_view w) const {
    std::string_view fields[3];
    for (int f = 0; f < 3 && !w.empty(); ++f) {
      const std::size_t slash = w.find('/');
      fields[f] = w.substr(0, slash);
      w = slash == std::string_view::npos ? std::string_view() : w.substr(slash + 1);
    }
    ObjCorner c;
    c.position = index(fields[0], mesh_.positions.size());
    if (!fields[1].empty()) c.uv = index(fields[1], mesh_.uvs.size());
    if (!fields[2].empty()) c.normal = normal_of_vn_[index(fields[2], normal_of_vn_.size())];
    return c;
  }

  void face(std::string_view rest) {
    std::vector<ObjCorner> corners;
    for (std::string_view w = word(rest); !w.empty() && w.front() != '#'; w = word(rest))
      corners.push_back(corner(w));
    if (corners.size() < 3) fail("a face needs 3 corners");
    std::vector<glm::vec3> polygon;
    for (const ObjCorner& c : corners) polygon.push_back(mesh_.positions[c.position]);
    for (const auto& [a, b, c] : triangulate(polygon))
      mesh_.triangles.push_back({{corners[a], corners[b], corners[c]}, material_});
  }

  int position_of(std::string_view w) const {
    return index(w.substr(0, w.find('/')), mesh_.positions.size());
  }

  void polyline(std::string_view rest) {
    std::vector<int> ends;
    for (std::string_view w = word(rest); !w.empty() && w.front() != '#'; w = word(rest))
      ends.push_back(position_of(w));
    if (ends.size() < 2) fail("a line needs 2 vertices");
    for (std::size_t i = 0; i + 1 < ends.size(); ++i) mesh_.lines.push_back({ends[i], ends[i + 1]});
  }

  void points(std::string_view rest) {
    for (std::string_view w = word(rest); !w.empty() && w.front() != '#'; w = word(rest))
      mesh_.points.push_back(position_of(w));
  }

  void use_material(std::string_view rest) {
    const std::string_view name = trimmed(rest);  // the whole rest: names hold spaces
    const auto [it, added] =
        material_of_name_.try_emplace(std::string(name), int(mesh_.material_names.size()));
    if (added) mesh_.material_names.push_back(as_export_text(name));
    material_ = it->second;
  }

  using Statement = void (ObjReader::*)(std::string_view);
  static constexpr std::pair<std::string_view, Statement> statements[] = {
      {"v", &ObjReader::vertex},           {"vt", &ObjReader::texture_coordinate},
      {"vn", &ObjReader::normal},          {"f", &ObjReader::face},
      {"l", &ObjReader::polyline},         {"p", &ObjReader::points},
      {"usemtl", &ObjReader::use_material}};

  std::string path_;
  ObjMesh& mesh_;
  int line_ = 0;
  bool any_colour_ = false;
  std::vector<int> normal_of_vn_;  // vn number - 1 -> index into normals, -1 for none
  int material_ = -1;
  std::unordered_map<std::string, int> material_of_name_;
};

}  // namespace

ObjMesh read_obj(const std::string& path) {
  const std::string text = as_utf8(read_file(path));
  ObjMesh mesh;
  ObjReader(path, mesh).read(text);
  return mesh;
}

}  // namespace gl33
