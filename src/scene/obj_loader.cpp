// OBJ parser: the whole file is read at once and walked with string_views. Indices are resolved
// (1-based or negative) against what is defined above each face, so an error names its line.
#include "scene/obj_loader.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <unordered_map>
#include <unordered_set>

#include "base/error.h"
#include "base/input_file.h"
#include "image/ppm.h"
#include "scene/mtl_loader.h"
#include "scene/triangulate.h"

namespace pipediff {

namespace {

using wavefront::next_token;
using wavefront::parse_float;
using wavefront::trim;

// What an index refers to, for messages ("vertex index 12 ... only 8 vertices").
struct IndexKind {
  const char* singular;
  const char* plural;
};
constexpr IndexKind vertex_kind{"vertex", "vertices"};
constexpr IndexKind uv_kind{"texture coordinate", "texture coordinates"};
constexpr IndexKind normal_kind{"normal", "normals"};

// Reads the next number-like token, stopping at the end or at a trailing `# comment`.
bool next_value(std::string_view& rest, std::string_view& token) {
  token = next_token(rest);
  return !token.empty() && token.front() != '#';
}

class ObjParser {
 public:
  ObjParser(const std::string& name, const std::string& base_dir, Scene& scene)
      : name_(name), base_dir_(base_dir), scene_(scene) {
    mesh_.name = name;
  }

  void parse(std::string_view text) {
    std::string decoded;
    const std::string_view decoded_text = wavefront::decode_text(text, decoded);
    wavefront::reject_binary(decoded_text, name_, "an OBJ file");
    wavefront::StatementReader reader(decoded_text);
    while (reader.next()) {
      line_ = reader.line();
      std::string_view rest = reader.statement();
      const std::string_view keyword = next_token(rest);
      if (keyword == "v") {
        read_vertex(rest);
      } else if (keyword == "vt") {
        read_uv(rest);
      } else if (keyword == "vn") {
        read_normal(rest);
      } else if (keyword == "f") {
        read_face(rest);
      } else if (keyword == "l") {
        read_polyline(rest);
      } else if (keyword == "p") {
        read_points(rest);
      } else if (keyword == "usemtl") {
        use_material(trim(rest));
      } else if (keyword == "mtllib") {
        read_material_libraries(trim(rest));
      } else if (keyword == "o" || keyword == "g" || keyword == "s") {
        // Object and group names and smoothing groups do not change what is drawn.
      } else {
        warn_unknown(keyword);
      }
    }
  }

  // Resolves the materials named by usemtl now that every mtllib has been read (an mtllib may
  // come after the usemtl that needs it) and hands over the mesh.
  Mesh finish() {
    std::vector<int> material_of_slot(slots_.size(), -1);
    for (std::size_t s = 0; s < slots_.size(); ++s) {
      const auto found = materials_by_name_.find(slots_[s].name);
      if (found != materials_by_name_.end()) {
        material_of_slot[s] = found->second;
      } else if (!slots_[s].name.empty()) {  // a bare `usemtl` without a material: default
        warn(name_ + ":" + std::to_string(slots_[s].first_line) + ": material '" + slots_[s].name +
             "' is not defined in any mtllib; its faces use the default material");
      }
    }
    for (Triangle& triangle : mesh_.triangles) {
      if (triangle.material >= 0) triangle.material = material_of_slot[triangle.material];
    }
    if (any_colour_) mesh_.colours = std::move(colours_);
    return std::move(mesh_);
  }

 private:
  // A number of this file's current line; see wavefront::parse_float.
  float number(std::string_view token, std::string_view what) {
    return wavefront::parse_float(token, name_, line_, what, &warned_trailing_text_);
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(name_, line_, message);
  }
  std::string where() const { return name_ + ":" + std::to_string(line_); }

  void read_vertex(std::string_view rest) {
    std::string_view tokens[6];
    int count = 0;
    for (std::string_view token; next_value(rest, token); ++count) {
      if (count < 6) tokens[count] = token;
    }
    // x y z, x y z w (w only weighs rational curves: ignored), or x y z r g b.
    if (count != 3 && count != 4 && count != 6) {
      fail("v needs 3 coordinates (x y z), optionally followed by a colour (r g b); found " +
           std::to_string(count) + " numbers");
    }
    mesh_.positions.emplace_back(number(tokens[0], "vertex x"), number(tokens[1], "vertex y"),
                                 number(tokens[2], "vertex z"));
    if (count == 4) number(tokens[3], "vertex w");
    glm::vec3 colour(1.0f);  // white for a vertex without a colour among ones with
    if (count == 6) {
      colour = {number(tokens[3], "vertex red"), number(tokens[4], "vertex green"),
                number(tokens[5], "vertex blue")};
      any_colour_ = true;
    }
    colours_.push_back(colour);
  }

  void read_uv(std::string_view rest) {
    std::string_view tokens[3];
    int count = 0;
    for (std::string_view token; next_value(rest, token); ++count) {
      if (count < 3) tokens[count] = token;
    }
    if (count < 1 || count > 3) {
      fail("vt needs 1 to 3 numbers (u [v [w]]); found " + std::to_string(count));
    }
    const float u = number(tokens[0], "texture u");
    const float v = count >= 2 ? number(tokens[1], "texture v") : 0.0f;
    if (count == 3) number(tokens[2], "texture w");
    mesh_.uvs.emplace_back(u, v);
  }

  void read_normal(std::string_view rest) {
    std::string_view tokens[3];
    int count = 0;
    for (std::string_view token; next_value(rest, token); ++count) {
      if (count < 3) tokens[count] = token;
    }
    if (count != 3) fail("vn needs 3 numbers (x y z); found " + std::to_string(count));
    const glm::dvec3 n(number(tokens[0], "normal x"), number(tokens[1], "normal y"),
                       number(tokens[2], "normal z"));
    // In double so that large components do not overflow while squaring.
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(length > 0.0) || !std::isfinite(length)) {
      if (!warned_zero_normal_) {
        warned_zero_normal_ = true;
        warn(where() + ": normal " + std::string(tokens[0]) + " " + std::string(tokens[1]) + " " +
             std::string(tokens[2]) +
             " has no direction; faces using it get no normal (later ones in this file too, "
             "without a further warning)");
      }
      normal_of_index_.push_back(-1);
      return;
    }
    normal_of_index_.push_back(int(mesh_.normals.size()));
    mesh_.normals.emplace_back(glm::vec3(n / length));
  }

  // An OBJ index as written: 1-based from the first, or negative counting back from the last
  // element defined so far. Returns the 0-based index.
  int resolve_index(std::string_view token, std::size_t count, const IndexKind& kind) const {
    std::string_view digits = token;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
    long long index = 0;
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, index);
    if (ec == std::errc::invalid_argument || ptr != end || digits.empty()) {
      fail("'" + std::string(token) + "' is not a " + kind.singular +
           " index; a face corner is written v, v/vt, v//vn or v/vt/vn with whole numbers");
    }
    if (index == 0) {
      fail(std::string(kind.singular) +
           " index 0 is not valid: OBJ indices start at 1 (negative ones count back from the "
           "last); fix the exporter or the file");
    }
    long long resolved = -1;  // an index too large for long long is out of range like any other
    if (ec == std::errc()) resolved = index > 0 ? index - 1 : (long long)count + index;
    if (resolved < 0 || resolved >= (long long)count) {
      fail(std::string(kind.singular) + " index " + std::string(token) + " is out of range (" +
           kind.plural + " defined above this line: " + std::to_string(count) +
           "); fix the index or the file");
    }
    return int(resolved);
  }

  // A corner `v`, `v/vt`, `v//vn` or `v/vt/vn`; an empty field (as in `2/`) means absent.
  Corner read_corner(std::string_view token) const {
    std::string_view fields[3];
    std::size_t start = 0;
    for (int field = 0;; ++field) {
      const std::size_t slash = token.find('/', start);
      const std::string_view text =
          token.substr(start, slash == std::string_view::npos ? slash : slash - start);
      if (field < 3) {
        fields[field] = text;
      } else if (!text.empty()) {
        fail("face corner '" + std::string(token) +
             "' has more than 3 fields; write v, v/vt, v//vn or v/vt/vn");
      }
      if (slash == std::string_view::npos) break;
      start = slash + 1;
    }
    if (fields[0].empty()) {
      fail("face corner '" + std::string(token) + "' has no vertex index; write v/vt/vn");
    }
    Corner corner;
    corner.position = resolve_index(fields[0], mesh_.positions.size(), vertex_kind);
    if (!fields[1].empty()) corner.uv = resolve_index(fields[1], mesh_.uvs.size(), uv_kind);
    if (!fields[2].empty()) {
      corner.normal =
          normal_of_index_[resolve_index(fields[2], normal_of_index_.size(), normal_kind)];
    }
    return corner;
  }

  void read_face(std::string_view rest) {
    corners_.clear();
    for (std::string_view token; next_value(rest, token);) {
      if (int(corners_.size()) == max_face_corners) {
        fail("a face of more than " + std::to_string(max_face_corners) +
             " corners; pipediff triangulates faces of up to " + std::to_string(max_face_corners) +
             ": split it into smaller faces");
      }
      corners_.push_back(read_corner(token));
    }
    if (corners_.size() < 3) {
      fail("a face needs at least 3 corners, this one has " + std::to_string(corners_.size()) +
           "; use `l` for a line or `p` for a point");
    }
    polygon_.clear();
    for (const Corner& corner : corners_) polygon_.push_back(mesh_.positions[corner.position]);
    for (const auto& [a, b, c] : triangulate_polygon(polygon_)) {
      Triangle triangle;
      triangle.corners = {corners_[a], corners_[b], corners_[c]};
      triangle.material = current_slot_;
      mesh_.triangles.push_back(triangle);
    }
  }

  // `l v1 v2 ...` or `l v1/vt1 ...`: only the positions matter for a polyline.
  int read_element_position(std::string_view token) const {
    const std::size_t slash = token.find('/');
    return resolve_index(token.substr(0, slash), mesh_.positions.size(), vertex_kind);
  }

  void read_polyline(std::string_view rest) {
    corners_.clear();
    for (std::string_view token; next_value(rest, token);) {
      Corner corner;
      corner.position = read_element_position(token);
      corners_.push_back(corner);
    }
    if (corners_.size() < 2) {
      fail("a line needs at least 2 vertices, this one has " + std::to_string(corners_.size()));
    }
    for (std::size_t i = 0; i + 1 < corners_.size(); ++i) {
      mesh_.lines.push_back({corners_[i].position, corners_[i + 1].position});
    }
  }

  void read_points(std::string_view rest) {
    const std::size_t before = mesh_.points.size();
    for (std::string_view token; next_value(rest, token);) {
      mesh_.points.push_back(read_element_position(token));
    }
    if (mesh_.points.size() == before) fail("p needs at least one vertex index");
  }

  // usemtl names are kept as slots until finish(), when every mtllib has been read.
  void use_material(std::string_view material_name) {
    const auto [it, inserted] =
        slot_of_name_.try_emplace(std::string(material_name), int(slots_.size()));
    if (inserted) slots_.push_back({it->first, line_});
    current_slot_ = it->second;
  }

  // `mtllib a.mtl b.mtl` lists several files, but a file name may also contain spaces: the
  // whole rest of the line is tried as one name first.
  void read_material_libraries(std::string_view rest) {
    if (rest.empty()) {
      warn(where() + ": mtllib names no file; it is ignored");
      return;
    }
    std::error_code ec;
    const std::string whole = wavefront::resolve_path(rest, base_dir_);
    if (std::filesystem::exists(whole, ec) || rest.find_first_of(" \t") == std::string_view::npos) {
      load_material_library(whole);
      return;
    }
    for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
      load_material_library(wavefront::resolve_path(token, base_dir_));
    }
  }

  void load_material_library(const std::string& path) {
    if (!loaded_libraries_.insert(path).second) return;
    std::string text;
    try {
      text = read_input_file(path, "an MTL file");
    } catch (const InputError& error) {
      warn(where() + ": material library not loaded (" + error.what() +
           "); faces using its materials get the default material");
      return;
    }
    // A malformed MTL is an error of its own, reported at its own file and line.
    load_mtl_from_string(text, path, std::filesystem::path(path).parent_path().string(), scene_,
                         materials_by_name_);
  }

  void warn_unknown(std::string_view keyword) {
    // Once per keyword, and only a few keywords: a file of junk should not flood the terminal.
    constexpr std::size_t most_reported = 5;
    if (warned_keywords_.size() > most_reported || !warned_keywords_.emplace(keyword).second)
      return;
    if (warned_keywords_.size() > most_reported) {
      warn(where() + ": more unsupported statements; no further ones are reported");
      return;
    }
    std::string shown;
    for (char c : keyword.substr(0, 24)) shown += (c >= ' ' && c <= '~') ? c : '?';
    warn(where() + ": '" + shown +
         "' statements are not supported and are ignored (warned once per file)");
  }

  struct MaterialSlot {
    std::string name;
    int first_line = 0;
  };

  bool warned_trailing_text_ = false;
  std::vector<glm::vec3> polygon_;  // the current face's corner positions, reused
  const std::string& name_;
  const std::string& base_dir_;
  Scene& scene_;
  Mesh mesh_;
  int line_ = 0;

  std::vector<glm::vec3> colours_;  // one per position; kept only when any vertex had one
  bool any_colour_ = false;
  std::vector<int> normal_of_index_;  // OBJ normal number - 1 -> mesh normal, -1 if zero
  bool warned_zero_normal_ = false;
  std::vector<Corner> corners_;  // scratch for the face being read

  std::vector<MaterialSlot> slots_;
  std::unordered_map<std::string, int> slot_of_name_;
  int current_slot_ = -1;  // triangles hold a slot until finish() turns it into a material
  std::unordered_map<std::string, int> materials_by_name_;
  std::unordered_set<std::string> loaded_libraries_;
  std::unordered_set<std::string> warned_keywords_;
};

}  // namespace

int load_obj_from_string(std::string_view text, const std::string& name,
                         const std::string& base_dir, Scene& scene) {
  const std::size_t materials_before = scene.materials.size();
  const std::size_t textures_before = scene.textures.size();
  try {
    ObjParser parser(name, base_dir, scene);
    parser.parse(text);
    scene.meshes.push_back(parser.finish());
  } catch (...) {
    // Leave the scene as it was: no materials or textures of a mesh that was never added.
    scene.materials.resize(materials_before);
    scene.textures.resize(textures_before);
    throw;
  }
  return int(scene.meshes.size()) - 1;
}

int load_obj(const std::string& path, Scene& scene) {
  const std::string text = read_input_file(path, "an OBJ file");
  return load_obj_from_string(text, path, std::filesystem::path(path).parent_path().string(),
                              scene);
}

}  // namespace pipediff
