// Building the vertices: world positions, normals, colours and ids of every model.
#include "geometry.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "failure.h"

namespace gl33 {
namespace {

// Unit (b - a) x (c - a): anticlockwise corners face the viewer. Zero for a triangle of no area.
glm::vec3 unit_face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = glm::length(n);
  return length > 0.0f ? n / length : glm::vec3(0.0f);
}

// notes 5.5: a normal for each position the OBJ gives none at, the direction of the sum of the
// unit normals of the faces around it, in world space.
std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& world, const ObjMesh& mesh) {
  std::vector<glm::vec3> sum(world.size(), glm::vec3(0.0f));
  for (const ObjTriangle& t : mesh.triangles) {
    const int a = t.corners[0].position, b = t.corners[1].position, c = t.corners[2].position;
    const glm::vec3 n = unit_face_normal(world[a], world[b], world[c]);
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  for (glm::vec3& n : sum) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f);
  }
  return sum;
}

void check_count(const Model& model, const char* what, std::size_t read, std::uint32_t exported) {
  if (read != exported) {
    throw Failure(*model.file + ": " + std::to_string(read) + " " + what +
                  " read, the export says " + std::to_string(exported) +
                  ": the primitive ids would not match");
  }
}

class Builder {
 public:
  explicit Builder(const Export& scene) : scene_(scene) {}

  void add(const Model& model, const ObjMesh& mesh) {
    std::vector<int> points = mesh.points;
    if (model.every_vertex_a_point && mesh.triangles.empty() && mesh.lines.empty()) {
      points.resize(mesh.positions.size());
      for (std::size_t i = 0; i < points.size(); ++i) points[i] = int(i);
    }
    check_count(model, "vertices", mesh.positions.size(), std::uint32_t(model.vertices));
    check_count(model, "triangles", mesh.triangles.size(), model.triangle_count);
    check_count(model, "line segments", mesh.lines.size(), model.line_count);
    check_count(model, "points", points.size(), model.point_count);

    std::vector<glm::vec3> world(mesh.positions.size());
    for (std::size_t i = 0; i < world.size(); ++i)
      world[i] = glm::vec3(model.model_to_world * glm::vec4(mesh.positions[i], 1.0f));
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model.model_to_world)));
    const std::vector<glm::vec3> smooth = smooth_normals(world, mesh);
    std::vector<int> material_of_name;  // ObjMesh::material_names -> Export::materials
    for (const std::string& name : mesh.material_names) {
      const auto found = model.materials.find(name);
      material_of_name.push_back(found == model.materials.end() ? -1 : found->second);
    }
    auto colour = [&](int position) {
      return mesh.colours.empty() ? glm::vec3(1.0f) : mesh.colours[position];
    };

    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
      const ObjTriangle& t = mesh.triangles[k];
      glm::vec3 p[3];
      for (int c = 0; c < 3; ++c) p[c] = world[t.corners[c].position];
      if (scene_.lighting.cull_near && behind_eye(p)) continue;
      const int material = t.material >= 0 ? material_of_name[t.material] : -1;
      const Material& m = material >= 0 ? scene_.materials[material] : scene_.default_material;
      if (triangles_.runs.empty() || triangles_.runs.back().material != material) {
        triangles_.runs.push_back(
            {RunKind::triangles, material, int(triangles_.vertices.size()), 0});
      }
      triangles_.runs.back().vertex_count += 3;
      const glm::vec3 face = unit_face_normal(p[0], p[1], p[2]);
      const glm::vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
      glm::vec3 bases[3];
      for (int c = 0; c < 3; ++c) bases[c] = m.diffuse * colour(t.corners[c].position);
      const glm::vec3 face_base = (bases[0] + bases[1] + bases[2]) / 3.0f;
      for (int c = 0; c < 3; ++c) {
        const ObjCorner& corner = t.corners[c];
        Vertex v;
        v.position = p[c];
        v.normal = corner.normal >= 0 ? normal_matrix * mesh.normals[corner.normal]
                                      : smooth[corner.position];
        if (glm::dot(v.normal, v.normal) == 0.0f) v.normal = face;
        v.face_normal = face;
        v.centroid = centroid;
        v.uv = corner.uv >= 0 ? mesh.uvs[corner.uv] : glm::vec2(0.0f);
        v.base = bases[c];
        v.face_base = face_base;
        v.id = model.first_triangle + std::uint32_t(k);
        triangles_.vertices.push_back(v);
      }
    }

    // Lines and points are unlit, in the default material's colour times the vertex colour.
    auto unlit = [&](int position, std::uint32_t id) {
      Vertex v;
      v.position = world[position];
      v.base = v.face_base = scene_.default_material.diffuse * colour(position);
      v.id = id;
      others_.vertices.push_back(v);
    };
    if (!mesh.lines.empty()) {
      others_.runs.push_back(
          {RunKind::lines, -1, int(others_.vertices.size()), int(2 * mesh.lines.size())});
      for (std::size_t k = 0; k < mesh.lines.size(); ++k) {
        unlit(mesh.lines[k][0], model.first_line + std::uint32_t(k));
        unlit(mesh.lines[k][1], model.first_line + std::uint32_t(k));
      }
    }
    if (!points.empty()) {
      others_.runs.push_back(
          {RunKind::points, -1, int(others_.vertices.size()), int(points.size())});
      for (std::size_t k = 0; k < points.size(); ++k)
        unlit(points[k], model.first_point + std::uint32_t(k));
    }
  }

  // The triangles, then the lines and points: drawn after every triangle, as ids number them.
  Geometry finish() {
    Geometry out = std::move(triangles_);
    const int offset = int(out.vertices.size());
    for (Run run : others_.runs) {
      run.first_vertex += offset;
      out.runs.push_back(run);
    }
    out.vertices.insert(out.vertices.end(), others_.vertices.begin(), others_.vertices.end());
    return out;
  }

 private:
  // The near rule `cull` (notes 3.5): a triangle with a corner at or behind the eye's plane is
  // dropped.
  bool behind_eye(const glm::vec3 (&p)[3]) const {
    for (int c = 0; c < 3; ++c)
      if (glm::dot(p[c] - scene_.eye, scene_.forward) >= 0.0f) return true;
    return false;
  }

  const Export& scene_;
  Geometry triangles_, others_;
};

}  // namespace

Geometry build_geometry(const Export& scene, const std::map<std::string, ObjMesh>& meshes) {
  Builder builder(scene);
  for (const Model& model : scene.models) {
    if (!model.file) {
      throw Failure("model '" + model.name +
                    "' has no file (pipediff made it in memory): nothing to read it from");
    }
    builder.add(model, meshes.at(*model.file));
  }
  return builder.finish();
}

}  // namespace gl33
