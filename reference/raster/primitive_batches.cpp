// The vertex stage's runs: which triangles each batch takes, and the stage itself for one batch.
#include "raster/primitive_batches.h"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "base/parallel_for.h"
#include "raster/llvmpipe/clipper.h"
#include "raster/llvmpipe/vertex_transform.h"
#include "raster/vertex_stage.h"
#include "shading/surface_shading.h"

namespace pipediff {
namespace {

// Whether GL keeps a point: its centre inside the view volume's sides (llvmpipe/points.h), as
// draw_llvm.c's clip mask has it, or under transform=notes as its window position has it.
bool centre_in_view(const ClipVertex& corner, const RasterVertex&, const RenderRequest&) {
  return (llvmpipe_clipmask(corner.clip) & 0xfu) == 0;  // the x and y planes' bits
}
bool centre_in_view(const CameraVertex&, const RasterVertex& r, const RenderRequest& request) {
  return r.window.x >= 0.0f && r.window.x <= float(request.width) && r.window.y >= 0.0f &&
         r.window.y <= float(request.height);
}

// OBJ `l` and `p` elements: drawn in the material's colour, unlit (they have no normal). Their
// ends go through the vertex stage as triangle corners do, so depth follows the same rule; one
// behind the camera drops its element (notes 3.5). Under lines=gl, GL's clipper drops a point
// whose centre is outside the view; the notes' square is cut at the image's edges instead.
template <class VertexStage>
void add_lines_and_points(const VertexStage& stage, const RenderRequest& request, const Mesh& mesh,
                          const WorldMesh& world, std::uint32_t primitive, ScreenPrimitives& out) {
  const Material& material = default_material();
  const bool gl_drops_points_outside = request.rules.lines == Lines::gl;
  const Surface unlit{&material, false};
  auto end_point = [&](int position, bool is_point) -> std::optional<RasterVertex> {
    Varyings v;
    v.world = world.positions[position];
    v.base = material.diffuse * vertex_colour(mesh, position);
    v.diffuse_light = glm::vec3(1.0f);
    const auto corner = stage.corner(world.positions[position], v);
    if (behind_camera(corner.camera)) return std::nullopt;
    const RasterVertex vertex = stage.to_raster(corner, unlit);
    if (!finite_pixel(vertex)) return std::nullopt;
    if (is_point && gl_drops_points_outside && !centre_in_view(corner, vertex, request))
      return std::nullopt;
    return vertex;
  };
  for (const auto& segment : mesh.lines) {
    const std::uint32_t id = primitive++;
    if (const auto a = end_point(segment[0], false)) {
      if (const auto b = end_point(segment[1], false)) emit_line(*a, *b, unlit, id, out);
    }
  }
  for (int position : mesh.points) {
    const std::uint32_t id = primitive++;
    if (const auto p = end_point(position, true)) {
      out.push_back(
          {ScreenPrimitive::Kind::point, {*p, RasterVertex{}, RasterVertex{}}, unlit, id});
    }
  }
}

// One batch's share of the scene: triangles [first, last) of an instance, or its lines and points.
struct Run {
  int instance;
  std::size_t first, last;
  bool lines_and_points;
  std::uint32_t first_id;
};

// Runs of about an eighth of a thread's share, so that threads finishing early take more; each
// instance's lines and points in a run after its triangles.
std::vector<Run> cut_into_runs(const Scene& scene, int threads) {
  std::size_t triangles = 0;
  for (const Instance& instance : scene.instances)
    triangles += scene.meshes[instance.mesh].triangles.size();
  const std::size_t run_length = std::max<std::size_t>(4096, triangles / (8 * threads) + 1);
  std::vector<Run> runs;
  std::uint32_t triangle_id = 0, other_id = std::uint32_t(triangles);
  for (int i = 0; i < int(scene.instances.size()); ++i) {
    const Mesh& mesh = scene.meshes[scene.instances[i].mesh];
    for (std::size_t first = 0; first < mesh.triangles.size(); first += run_length) {
      const std::size_t last = std::min(mesh.triangles.size(), first + run_length);
      runs.push_back({i, first, last, false, triangle_id});
      triangle_id += std::uint32_t(last - first);
    }
    if (!mesh.lines.empty() || !mesh.points.empty()) {
      runs.push_back({i, 0, 0, true, other_id});
      other_id += std::uint32_t(mesh.lines.size() + mesh.points.size());
    }
  }
  return runs;
}

// Gouraud: every position of each instance of one material lit once (shading/surface_shading.h,
// light_positions), in runs of positions on every thread; none for instances of several.
std::vector<std::vector<LightTerms>> lit_positions_of_instances(
    const Scene& scene, const std::vector<WorldMesh>& worlds, const EyeSpace* eye,
    const LightingModel& lighting, const PipelineRules& rules, int threads) {
  struct Positions {
    int instance;
    std::size_t first, last;
  };
  constexpr std::size_t run_length = 8192;
  std::vector<std::vector<LightTerms>> lit(worlds.size());
  std::vector<Positions> runs;
  for (int i = 0; i < int(worlds.size()); ++i) {
    if (!worlds[i].one_material) continue;
    const std::size_t count = worlds[i].positions.size();
    lit[i].resize(count);
    for (std::size_t first = 0; first < count; first += run_length)
      runs.push_back({i, first, std::min(count, first + run_length)});
  }
  parallel_for(int(runs.size()), threads, [&](int r) {
    const Positions& run = runs[r];
    const Mesh& mesh = scene.meshes[scene.instances[run.instance].mesh];
    light_positions(scene, lighting, rules, mesh, worlds[run.instance], run.first, run.last,
                    lit[run.instance].data(), eye);
  });
  return lit;
}

// Every primitive once: each triangle lit at its vertices (shade_triangle), then taken to pixels
// by the stage; lines and points after each mesh's triangles.
template <class VertexStage>
void run_stage(const VertexStage& stage, const Scene& scene, const std::vector<WorldMesh>& worlds,
               const EyeSpace* eye, const RenderRequest& request, const LightingModel& lighting,
               int threads, const TileGrid* grid, std::vector<PrimitiveBatch>& batches) {
  const std::vector<std::vector<LightTerms>> lit =
      request.shading == Shading::gouraud
          ? lit_positions_of_instances(scene, worlds, eye, lighting, request.rules, threads)
          : std::vector<std::vector<LightTerms>>();
  const std::vector<Run> runs = cut_into_runs(scene, threads);
  batches.resize(runs.size());
  parallel_for(int(runs.size()), threads, [&](int r) {
    const Run& run = runs[r];
    const Mesh& mesh = scene.meshes[scene.instances[run.instance].mesh];
    const WorldMesh& world = worlds[run.instance];
    ScreenPrimitives& out = batches[r].primitives;
    out.clear();  // its capacity kept
    if (run.lines_and_points) {
      add_lines_and_points(stage, request, mesh, world, run.first_id, out);
    } else {
      out.reserve(run.last - run.first);
      std::uint32_t id = run.first_id;
      const LightTerms* lit_positions =
          lit.empty() || lit[run.instance].empty() ? nullptr : lit[run.instance].data();
      for (std::size_t t = run.first; t < run.last; ++t) {
        stage.triangle(shade_triangle(scene, lighting, request.rules, request.shading, mesh, world,
                                      mesh.triangles[t], lit_positions, eye),
                       id++, out);
      }
    }
    if (grid) batches[r].bins.bin(*grid, out);
  });
}

}  // namespace

std::vector<WorldMesh> world_meshes(const Scene& scene, int threads) {
  std::vector<WorldMesh> worlds(scene.instances.size());
  parallel_for(int(worlds.size()), threads, [&](int i) {
    const Instance& instance = scene.instances[i];
    worlds[i] = to_world(scene.meshes[instance.mesh], instance.model_to_world, true);
  });
  return worlds;
}

void run_vertex_stage(const Scene& scene, const std::vector<WorldMesh>& worlds, const EyeSpace* eye,
                      const RenderRequest& request, const LightingModel& lighting, int threads,
                      const TileGrid* grid, std::vector<PrimitiveBatch>& batches) {
  if (request.rules.transform == Transform::matrix) {
    run_stage(MatrixVertexStage(scene, request), scene, worlds, eye, request, lighting, threads,
              grid, batches);
  } else {
    run_stage(NotesVertexStage(scene, request), scene, worlds, eye, request, lighting, threads,
              grid, batches);
  }
}

}  // namespace pipediff
