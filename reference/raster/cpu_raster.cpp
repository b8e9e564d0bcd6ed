// cpu-raster: from scene to Frame by the notes' rasteriser.
#include "raster/cpu_raster.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "pipeline/clip_space.h"
#include "pipeline/depth_range.h"
#include "raster/gl_lines.h"
#include "raster/line.h"
#include "raster/llvmpipe_clipper.h"
#include "raster/llvmpipe_planes.h"
#include "raster/pixel_centres.h"
#include "raster/projection.h"
#include "raster/rakes.h"
#include "scene/camera.h"
#include "scene/normals.h"
#include "shading/lighting.h"
#include "shading/surface_shading.h"
#include "shading/texture_sampling.h"

namespace pipediff {
namespace {

// A vertex in pixel space with its attributes: what the rakes and lines interpolate.
struct RasterVertex {
  glm::vec2 pixel{0.0f};
  Varyings v;
  glm::vec2 window{0.0f};  // GL's window coordinates (y up)
};

RasterVertex lerp(const RasterVertex& a, const RasterVertex& b, float t) {
  return {pipediff::lerp(a.pixel, b.pixel, t), lerp(a.v, b.v, t),
          pipediff::lerp(a.window, b.window, t)};
}

// Everything one render shares.
struct RasterContext {
  const Scene& scene;
  const RenderRequest& request;
  ImagePlane plane;
  LightingModel lighting;
  Frame& frame;
  float near_distance;              // GL's near plane (depth_range.h), for the `clip` rule
  DepthMapping depth;               // GL's window depth, for the `window-z24` rule
  glm::mat4 model_view_projection;  // world to clip space, for the `transform=matrix` rule
};

// The depth test of notes 3.4.1 (larger 1/|z| is nearer) and the write.
void write_pixel(const RasterContext& context, int x, int y, std::uint32_t primitive,
                 const Surface& surface, const Varyings& v) {
  Frame& frame = context.frame;
  const std::size_t i = frame.index(x, y);
  float depth = v.inverse_depth;
  if (context.request.rules.depth == DepthRule::window_z24) {
    // A 24-bit depth buffer holds z (2^24 - 1) rounded; ties then go to the first drawn. As
    // llvmpipe converts it (lp_bld_conv.c, lp_build_clamped_float_to_unsigned_norm: 24 bits are
    // the float mantissa's plus one): the product in float, then rounded to nearest even. The
    // float product is itself rounded (to 1/2 or 1/4 step at the depths of most scenes), which
    // decides which of two nearly equal depths wins: the edge two triangles share in wireframe.
    constexpr float steps = 16777215.0f;
    depth = float(double(std::nearbyint(std::clamp(depth, 0.0f, 1.0f) * steps)) / double(steps));
  }
  if (!(depth > frame.depth[i])) return;
  frame.depth[i] = depth;
  frame.primitive[i] = primitive;
  const Varyings pixel = v.one_over_w == 1.0f ? v : scaled(v, 1.0f / v.one_over_w);
  const glm::vec3 colour =
      shade_point(context.scene, context.lighting, context.request.rules, surface, pixel);
  frame.colour[i] = context.request.rules.colour_out == ColourOut::clamp_round_even
                        ? to_rgba8_round_even(colour)
                        : to_rgba8_truncate(colour);
}

// A corner before projection: its camera-space position (notes 2.3), its clip coordinates
// (GL's one matrix, used under `transform=matrix`) and its attributes.
struct ClipVertex {
  glm::vec3 camera{0.0f};
  glm::vec4 clip{0.0f};
  Varyings v;
  bool made_by_clipper = false;  // a corner llvmpipe's clipper made (llvmpipe_clipper.h)
};

ClipVertex clip_vertex(const RasterContext& context, glm::vec3 world) {
  ClipVertex c;
  c.camera = world_to_camera(context.scene.camera, world);
  // Summed column by column from the left, as GLSL's matrix times vector is compiled (Mesa's
  // NIR, without fused multiply-adds on llvmpipe); glm adds the pairs (0, 1) and (2, 3) first.
  const glm::mat4& m = context.model_view_projection;
  c.clip = ((m[0] * world.x + m[1] * world.y) + m[2] * world.z) + m[3];
  c.v.world = world;
  return c;
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
  return {pipediff::lerp(a.camera, b.camera, t), a.clip + t * (b.clip - a.clip), lerp(a.v, b.v, t)};
}

// The `clip` near-plane rule: the part of the polygon at distance >= `near` (Sutherland and
// Hodgman against one plane, in camera space, where clip coordinates are linear).
std::vector<ClipVertex> clip_near(const std::vector<ClipVertex>& polygon, float near) {
  std::vector<ClipVertex> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const ClipVertex& a = polygon[i];
    const ClipVertex& b = polygon[(i + 1) % polygon.size()];
    const float da = -a.camera.z - near, db = -b.camera.z - near;
    if (da >= 0.0f) out.push_back(a);
    if ((da >= 0.0f) != (db >= 0.0f)) out.push_back(lerp(a, b, da / (da - db)));
  }
  return out;
}

// GL's way from clip coordinates to the window: divide by w, then the viewport transform
// (x_w = x_ndc W/2 + W/2, y up). The notes' pixel coordinate puts integers at pixel centres
// with y down: x_w - 1/2 and H - y_w - 1/2.
RasterVertex to_raster_by_matrix(const RasterContext& context, const ClipVertex& c) {
  const float one_over_w = 1.0f / c.clip.w;
  const float half_w = 0.5f * float(context.frame.width),
              half_h = 0.5f * float(context.frame.height);
  // One fused multiply-add, as llvmpipe's draw module does it (draw_llvm.c, generate_viewport:
  // lp_build_fmuladd(x * (1 / w), scale, translate)); the same as two steps when W/2 is a
  // power of two. A corner the clipper made gets its window position from draw_pipe_clip.c's
  // interp instead, in C: x * (1 / w) * scale + translate, unfused.
  const float x_window = c.made_by_clipper ? c.clip.x * one_over_w * half_w + half_w
                                           : std::fma(c.clip.x * one_over_w, half_w, half_w);
  const float y_window = c.made_by_clipper ? c.clip.y * one_over_w * half_h + half_h
                                           : std::fma(c.clip.y * one_over_w, half_h, half_h);
  RasterVertex r;
  r.pixel = {x_window - 0.5f, float(context.frame.height) - y_window - 0.5f};
  r.window = {x_window, y_window};
  r.v = c.v;
  if (context.request.rules.interpolation == Interpolation::perspective) {
    r.v = scaled(r.v, one_over_w);
  }
  r.v.inverse_depth = context.request.rules.depth == DepthRule::window_z24
                          ? c.clip.z * one_over_w * 0.5f + 0.5f
                          : inverse_depth(c.camera);
  return r;
}

// Pixel position, depth (as the depth rule says) and the perspective step of one corner.
RasterVertex to_raster(const RasterContext& context, const ClipVertex& c) {
  if (context.request.rules.transform == Transform::matrix) return to_raster_by_matrix(context, c);
  RasterVertex r;
  r.pixel = project_to_pixel(c.camera, context.plane);
  // GL's window coordinates of the notes' projection, for GL's lines (gl_lines.h).
  r.window = {r.pixel.x + 0.5f, float(context.frame.height) - 0.5f - r.pixel.y};
  r.v = c.v;
  if (context.request.rules.interpolation == Interpolation::perspective) {
    r.v = scaled(r.v, 1.0f / (context.plane.focal_length - c.camera.z));
  }
  r.v.inverse_depth = context.request.rules.depth == DepthRule::window_z24
                          ? window_depth(context.depth, context.plane.focal_length, c.camera.z)
                          : inverse_depth(c.camera);
  return r;
}

// A primitive in pixel space, ready to be drawn into any band of rows.
struct ScreenPrimitive {
  enum class Kind : std::uint8_t { triangle, line, point };
  Kind kind = Kind::triangle;
  std::array<RasterVertex, 3> corners;  // a line uses two, a point one
  Surface surface;
  std::uint32_t id = 0;
  // A triangle llvmpipe draws as it is (no corner outside the clip volume, GL's window
  // coordinates known): its attributes are interpolated as llvmpipe does it.
  bool llvmpipe_planes = false;
};

// Everything the vertex stage produced, in scene order: the order the depth test sees.
using ScreenPrimitives = std::vector<ScreenPrimitive>;

bool finite_pixel(const RasterVertex& c) {
  return std::isfinite(c.pixel.x) && std::isfinite(c.pixel.y);
}

// Whether the `faces` rule drops the triangle: counter-clockwise as the camera sees it is the
// front. Pixel y points down, so a front face has a negative signed area in pixel space.
bool culled(const RasterContext& context, const std::array<RasterVertex, 3>& corners) {
  const glm::vec2 e1 = corners[1].pixel - corners[0].pixel,
                  e2 = corners[2].pixel - corners[0].pixel;
  const float pixel_area = e1.x * e2.y - e1.y * e2.x;
  return context.request.rules.faces == Faces::cull_back && !(pixel_area < 0.0f);
}

void emit_triangle(const RasterContext& context, const std::array<RasterVertex, 3>& corners,
                   const Surface& surface, std::uint32_t primitive, ScreenPrimitives& out,
                   bool llvmpipe_planes = false) {
  if (!std::all_of(corners.begin(), corners.end(), finite_pixel) || culled(context, corners)) {
    return;
  }
  out.push_back({ScreenPrimitive::Kind::triangle, corners, surface, primitive, llvmpipe_planes});
}

void emit_line(const RasterVertex& a, const RasterVertex& b, const Surface& surface,
               std::uint32_t primitive, ScreenPrimitives& out) {
  if (finite_pixel(a) && finite_pixel(b)) {
    out.push_back({ScreenPrimitive::Kind::line, {a, b, RasterVertex{}}, surface, primitive});
  }
}

// The varyings of one triangle or line as llvmpipe interpolates them (llvmpipe_planes.h,
// gl_lines.h): a plane per float component, from the corners in llvmpipe's order. The values at a
// pixel still carry the perspective 1/w (as one_over_w, the w plane's value), divided out by
// write_pixel as llvmpipe does: times 1 / w.
class LlvmpipeVaryings {
 public:
  LlvmpipeVaryings(const std::array<RasterVertex, 3>& corners, int height) : height_(height) {
    const RasterVertex *v0 = &corners[0], *v1 = &corners[1], *v2 = &corners[2];
    if (llvmpipe_swaps_01(v0->window, v1->window, v2->window)) std::swap(v0, v1);
    const LlvmpipeSetup setup(v0->window, v1->window, v2->window);
    int k = 0;
    for_each_component(
        [&](float a0, float a1, float a2) { planes_[k++] = setup.plane(a0, a1, a2); }, v0->v, v1->v,
        v2->v);
  }

  // A line's, from its ends as drawn.
  LlvmpipeVaryings(const GlLine& line, const RasterVertex& v1, const RasterVertex& v2, int height)
      : height_(height) {
    int k = 0;
    for_each_component([&](float a1, float a2) { planes_[k++] = line.plane(a1, a2); }, v1.v, v2.v);
  }

  // At pixel (x, y) of pipediff's pixel space (rows from the top); llvmpipe counts rows of a
  // framebuffer object from GL's window origin, the bottom.
  Varyings at(int x, int y) const {
    const float fx = float(x), fy = float(height_ - 1 - y);
    Varyings out;
    int k = 0;
    for_each_component([&](float& c) { c = planes_[k++].at(fx, fy); }, out);
    return out;
  }

 private:
  std::array<AttributePlane, varying_components> planes_;
  int height_;
};

// The raster stage for rows [row_begin, row_end): rakes (3.3), pixel centres, or lines (3.2).
void draw_primitive(const RasterContext& context, const ScreenPrimitive& p, int row_begin,
                    int row_end) {
  const int width = context.frame.width, height = context.frame.height;
  auto plot = [&](int x, int y, const RasterVertex& r) {
    if (y >= row_begin && y < row_end) write_pixel(context, x, y, p.id, p.surface, r.v);
  };
  const auto& c = p.corners;
  // notes 3.2's DDA, or GL's lines as llvmpipe draws them (gl_lines.h), in GL's window
  // coordinates, attributes by llvmpipe's planes.
  auto stroke = [&](const RasterVertex& a, const RasterVertex& b) {
    if (context.request.rules.lines == Lines::gl) {
      const GlLine line(a.window, b.window);
      const LlvmpipeVaryings varyings(line, a, b, height);
      line.for_each_pixel(width, height, [&](int x, int gl_y) {
        const int y = height - 1 - gl_y;
        if (y >= row_begin && y < row_end) {
          write_pixel(context, x, y, p.id, p.surface, varyings.at(x, y));
        }
      });
    } else {
      draw_line(a, b, width, height, plot);
    }
  };
  switch (p.kind) {
    case ScreenPrimitive::Kind::point: {
      const long long x = round_to_pixel(c[0].pixel.x), y = round_to_pixel(c[0].pixel.y);
      if (x >= 0 && x < width && y >= row_begin && y < row_end) plot(int(x), int(y), c[0]);
      return;
    }
    case ScreenPrimitive::Kind::line: stroke(c[0], c[1]); return;
    case ScreenPrimitive::Kind::triangle:
      if (context.request.wireframe) {
        // As the draw module's unfilled stage (draw_pipe_unfilled.c, lines) sends a triangle's
        // edges on: v2 to v0, v0 to v1, v1 to v2.
        for (int k = 0; k < 3; ++k) stroke(c[(k + 2) % 3], c[k]);
      } else if (context.request.rules.coverage == Coverage::pixel_centre && p.llvmpipe_planes) {
        const LlvmpipeVaryings varyings(c, height);
        auto covered = [&](int x, int y) {
          if (y >= row_begin && y < row_end) {
            write_pixel(context, x, y, p.id, p.surface, varyings.at(x, y));
          }
        };
        for_each_covered_pixel_centre(c[0].pixel, c[1].pixel, c[2].pixel, width, height, covered,
                                      row_begin, row_end);
      } else if (context.request.rules.coverage == Coverage::pixel_centre) {
        fill_triangle_pixel_centres(c[0], c[1], c[2], width, height, plot, row_begin, row_end);
      } else {
        fill_triangle_rakes(c[0], c[1], c[2], width, height, plot, row_begin, row_end);
      }
      return;
  }
}

// The vertex stage of one triangle: camera space, culling or clipping, lighting at the
// vertices, projection.
void process_triangle(const RasterContext& context, const Mesh& mesh, const WorldMesh& world,
                      const Triangle& triangle, std::uint32_t primitive, ScreenPrimitives& out) {
  const PipelineRules& rules = context.request.rules;
  const ShadedTriangle shaded = shade_triangle(context.scene, context.lighting, rules,
                                               context.request.shading, mesh, world, triangle);
  std::array<ClipVertex, 3> corners;
  bool any_behind = false, any_near = false;
  for (int k = 0; k < 3; ++k) {
    corners[k] = clip_vertex(context, shaded.positions[k]);
    corners[k].v = shaded.corners[k];
    any_behind = any_behind || behind_camera(corners[k].camera);
    any_near = any_near || -corners[k].camera.z < context.near_distance;
  }
  if (any_behind && rules.near_plane == NearPlane::cull) return;  // notes 3.5
  const Surface& surface = shaded.surface;

  if (rules.transform == Transform::matrix) {
    // As llvmpipe: a triangle with a corner outside the clip volume goes through the draw
    // module's clipper (llvmpipe_clipper.h), its fan drawn with llvmpipe's planes, one
    // primitive for the whole fan. GL's near plane is one of the clipper's; under near=cull
    // (the notes' rule) it is left out, so that only triangles behind the camera are dropped.
    unsigned clipmask = 0;
    for (const ClipVertex& c : corners) clipmask |= llvmpipe_clipmask(c.clip);
    if (rules.near_plane != NearPlane::clip) clipmask &= ~llvmpipe_near_plane_bit;
    if (clipmask == 0) {
      emit_triangle(context,
                    {to_raster(context, corners[0]), to_raster(context, corners[1]),
                     to_raster(context, corners[2])},
                    surface, primitive, out, true);
      return;
    }
    auto interp = [](const ClipVertex& from, const ClipVertex& to, float t) {
      ClipVertex made = lerp(from, to, t);  // from + t (to - from), as interp's LINTERP
      made.made_by_clipper = true;
      return made;
    };
    if (context.request.wireframe) {
      // glPolygonMode(GL_LINE): the draw module culls the whole triangle first, then clips it;
      // its unfilled stage (draw_pipe_unfilled.c) draws the polygon's flagged edges in order,
      // each as a line, so that the parts of the triangle's edges inside are drawn and the
      // edges along the clip planes are not.
      const std::array<RasterVertex, 3> whole = {to_raster(context, corners[0]),
                                                 to_raster(context, corners[1]),
                                                 to_raster(context, corners[2])};
      if (culled(context, whole)) return;
      const auto polygon = llvmpipe_clip_triangle_with_edges(corners, clipmask, interp);
      std::vector<RasterVertex> raster;
      for (const auto& corner : polygon) raster.push_back(to_raster(context, corner.v));
      for (std::size_t k = 0; k < polygon.size(); ++k) {
        if (polygon[k].draws_edge()) {
          emit_line(raster[k], raster[(k + 1) % raster.size()], surface, primitive, out);
        }
      }
      return;
    }
    const std::vector<ClipVertex> polygon = llvmpipe_clip_triangle(corners, clipmask, interp);
    std::vector<RasterVertex> raster;
    for (const ClipVertex& c : polygon) raster.push_back(to_raster(context, c));
    for (std::size_t k = 0; k + 2 < raster.size(); ++k) {
      emit_triangle(context, llvmpipe_fan_triangle(raster, k), surface, primitive, out, true);
    }
    return;
  }
  if (rules.near_plane == NearPlane::clip && any_near) {
    // GL's near plane: cut the triangle there and draw what is left as a fan.
    const std::vector<ClipVertex> polygon =
        clip_near({corners.begin(), corners.end()}, context.near_distance);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
      emit_triangle(context,
                    {to_raster(context, polygon[0]), to_raster(context, polygon[i]),
                     to_raster(context, polygon[i + 1])},
                    surface, primitive, out);
    }
    return;
  }
  emit_triangle(context,
                {to_raster(context, corners[0]), to_raster(context, corners[1]),
                 to_raster(context, corners[2])},
                surface, primitive, out);
}

// OBJ `l` and `p` elements: drawn in the material's colour, unlit (they have no normal).
void process_lines_and_points(const RasterContext& context, const Mesh& mesh,
                              const WorldMesh& world, std::uint32_t& primitive,
                              ScreenPrimitives& out) {
  const Material& material = default_material();
  // Projected like triangle corners (to_raster), so depth follows the same rule; one behind
  // the camera drops its element (notes 3.5).
  auto unlit = [&](int position, RasterVertex& vertex) {
    ClipVertex c = clip_vertex(context, world.positions[position]);
    if (behind_camera(c.camera)) return false;
    c.v.base = material.diffuse * vertex_colour(mesh, position);
    c.v.diffuse_light = glm::vec3(1.0f);
    vertex = to_raster(context, c);
    return std::isfinite(vertex.pixel.x) && std::isfinite(vertex.pixel.y);
  };
  const Surface unlit_surface{&material, false};
  for (const auto& segment : mesh.lines) {
    ScreenPrimitive line{ScreenPrimitive::Kind::line, {}, unlit_surface, primitive++};
    if (unlit(segment[0], line.corners[0]) && unlit(segment[1], line.corners[1])) {
      out.push_back(line);
    }
  }
  for (int position : mesh.points) {
    ScreenPrimitive point{ScreenPrimitive::Kind::point, {}, unlit_surface, primitive++};
    if (unlit(position, point.corners[0])) out.push_back(point);
  }
}

// The stage loop of one render.
Frame render_cpu_raster(const Scene& scene, const RenderRequest& request) {
  const glm::vec3 bg = scene.settings.background;
  Frame frame(request.width, request.height, to_rgba8_truncate(bg), 0.0f);
  LightingModel lighting;
  lighting.lights = &scene.lights;
  lighting.eye = scene.camera.position;
  lighting.ambient = scene.settings.ambient;
  lighting.specular = request.rules.specular;
  lighting.falloff = request.rules.falloff;
  lighting.ambient_rule = request.rules.ambient;
  const DepthRange range = scene_depth_range(scene);
  const RasterContext context{
      scene,
      request,
      image_plane(scene.camera, request.width, request.height),
      lighting,
      frame,
      range.near_distance,
      depth_mapping(range, scene.camera.focal_length),
      model_view_projection(scene, clip_mapping(scene, request.width, request.height))};

  // Primitive ids: triangles of every instance in order first, then lines and points.
  std::uint32_t triangle_id = 0, other_id = 0;
  for (const Instance& instance : scene.instances)
    other_id += scene.meshes[instance.mesh].triangles.size();

  // The vertex stage, once for every primitive, in scene order.
  ScreenPrimitives primitives;
  const bool need_normals = request.shading != Shading::flat;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    const WorldMesh world = to_world(mesh, instance.model_to_world, need_normals);
    for (const Triangle& triangle : mesh.triangles) {
      process_triangle(context, mesh, world, triangle, triangle_id++, primitives);
    }
    process_lines_and_points(context, mesh, world, other_id, primitives);
  }

  // The raster stage in bands of rows, one thread a band at a time. Each band sees every
  // primitive in scene order and owns its pixels, so the picture is the same on any number
  // of threads, bit for bit.
  constexpr int band_rows = 32;
  const int bands = (request.height + band_rows - 1) / band_rows;
  std::atomic<int> next_band{0};
  auto work = [&] {
    for (int band; (band = next_band++) < bands;) {
      const int begin = band * band_rows, end = std::min(request.height, begin + band_rows);
      for (const ScreenPrimitive& p : primitives) draw_primitive(context, p, begin, end);
    }
  };
  const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, std::min(bands, 16));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return frame;
}

class CpuRasterRenderer final : public Renderer {
 public:
  CpuRasterRenderer() : Renderer(cpu_raster_capabilities()) {}

 private:
  void on_load(const Scene&) override {}
  Frame draw(const Scene& scene, const RenderRequest& request) override {
    return render_cpu_raster(scene, request);
  }
};

}  // namespace

const PipelineCapabilities& cpu_raster_capabilities() {
  static const PipelineCapabilities capabilities = {
      .pipeline = "cpu-raster",
      .description = "the notes' rasteriser (sections 2, 3, 5)",
      .shadows_limit = "only cpu-ray casts shadows; cpu-raster lights every point from every light",
      .rules = RuleSupport()
                   .any(RuleId::coverage)       // rakes (3.3), or llvmpipe's pixel centres
                   .any(RuleId::interpolation)  // affine (3.3.1), or perspective-correct
                   .any(RuleId::near_plane)     // cull (3.5), or clip (llvmpipe's clipper)
                   .any(RuleId::depth)          // 1/|z| (3.4.1), or llvmpipe's z24
                   .any(RuleId::faces)
                   .any(RuleId::specular)  // the lighting rules: shading/lighting.h
                   .any(RuleId::falloff)
                   .any(RuleId::ambient)
                   .any(RuleId::colour_out)
                   .any(RuleId::texture)     // shading/texture_sampling.h
                   .any(RuleId::lines)       // the DDA (3.2), or llvmpipe's lines
                   .any(RuleId::flat)        // shading/surface_shading.h
                   .any(RuleId::transform)   // the notes' steps, or llvmpipe's one matrix
                   .any(RuleId::intersect),  // a ray caster's: nothing to follow, either is kept
  };
  return capabilities;
}

std::unique_ptr<Renderer> make_cpu_raster_renderer() {
  return std::make_unique<CpuRasterRenderer>();
}

}  // namespace pipediff
