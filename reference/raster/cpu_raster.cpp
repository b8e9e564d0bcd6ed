// cpu-raster's stage loop: the request's rules pick the strategies of each stage once per render
// (the notes' own, or GL's as llvmpipe computes them: llvmpipe/); then the vertex stage in batches
// (primitive_batches.h), the raster stage a tile at a time (tiles.h), and the fragment stage
// (depth test and shading) run. A pixel's trace runs the same stages with a fragment stage that
// watches the one pixel.
#include "raster/cpu_raster.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "base/always_inline.h"
#include "base/parallel_for.h"
#include "pipeline/eye_space.h"
#include "raster/line.h"
#include "raster/llvmpipe/coverage.h"
#include "raster/llvmpipe/depth.h"
#include "raster/llvmpipe/lines.h"
#include "raster/llvmpipe/points.h"
#include "raster/llvmpipe/varyings.h"
#include "raster/pixel_rounding.h"
#include "raster/primitive_batches.h"
#include "raster/rakes.h"
#include "raster/screen_primitive.h"
#include "raster/tiles.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "shading/lanes.h"
#include "shading/lighting.h"
#include "shading/surface_shading.h"

namespace pipediff {
namespace {

// ---- The raster stage: a strategy per kind of primitive, each drawing into one tile (tiles.h) and
// handing its pixels to the fragment stage (FragmentStage::write, below).

struct PixelTracer;

// What the raster and fragment stages of one render share.
struct RasterContext {
  const Scene& scene;
  const PipelineRules& rules;
  const LightingModel& lighting;
  Frame& frame;
  int point_size;                 // pixels across an OBJ point (point_pixels)
  PixelTracer* tracer = nullptr;  // a pixel's trace only: the pixel the fragment stage watches
};

// Fragments lit per pixel (Phong) that passed the depth test, waiting to be shaded Lanes::count at
// a time: eight pixels of one primitive, from any of its runs in the tile.
struct HeldFragments {
  // Nothing made until a fragment is held: eight Varyings made (and zeroed, as GLM_FORCE_CTOR_INIT
  // has it) for every triangle cost more than a small triangle's pixels.
  HeldFragments() {}
  union {
    Varyings attributes[Lanes::count];  // [0, count) made by hold()
  };
  std::size_t pixel[Lanes::count];
  int count = 0;
};

// Every drawer hands the fragment stage the pixel, its attributes and the sample: the point in
// pixel space where the attributes were taken (a trace shows it; the render ignores it). Each
// draws inside the clip it is given (its rasteriser clips), the tile a thread draws.

// plot(x, y, vertex) for the notes' rasterisers: the vertex's attributes to the fragment stage;
// the sample is the vertex's own position (a rake's or a line's step).
template <class Fragments>
auto plot_into(const RasterContext& context, const ScreenPrimitive& p) {
  return [&context, &p](int x, int y, const RasterVertex& r) {
    Fragments::write(context, x, y, p, r.v, r.pixel);
  };
}

// The centre of pixel (x, y) in pixel space: where GL's rules sample.
glm::vec2 pixel_centre(int x, int y) { return {float(x), float(y)}; }

// The point's square: `size` pixels each way from column x0 and row y0, those inside the clip.
template <class Plot>
void plot_square(long long x0, long long y0, int size, PixelRect clip, const RasterVertex& c,
                 Plot&& plot) {
  for (long long y = std::max<long long>(y0, clip.y0); y < std::min<long long>(y0 + size, clip.y1);
       ++y) {
    for (long long x = std::max<long long>(x0, clip.x0);
         x < std::min<long long>(x0 + size, clip.x1); ++x) {
      plot(int(x), int(y), c);
    }
  }
}

// A point: the size x size pixels nearest it, as the notes round (at size 1, the pixel nearest
// it), cut at the image's edges.
template <class Fragments>
void draw_point(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) {
  const RasterVertex& c = p.corners[0];
  const float half = float(context.point_size - 1) * 0.5f;
  plot_square(round_to_pixel(c.pixel.x - half), round_to_pixel(c.pixel.y - half),
              context.point_size, clip, c, plot_into<Fragments>(context, p));
}

// GL's point, a square of side point_size, as llvmpipe draws it (llvmpipe/points.h: the vertex
// stage has dropped those whose centre is outside the view); its attributes are the vertex's, as
// llvmpipe's constant planes give them.
template <class Fragments>
void draw_point_gl(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) {
  const RasterVertex& c = p.corners[0];
  const glm::ivec2 lower_left = gl_point_pixel(c.window, context.point_size);
  const long long top = context.frame.height - 1ll - (lower_left.y + context.point_size - 1ll);
  plot_square(lower_left.x, top, context.point_size, clip, c, plot_into<Fragments>(context, p));
}

// How a line from a to b is drawn: `lines=dda` or `lines=gl`.
using Stroke = void (*)(const RasterContext&, const ScreenPrimitive&, const RasterVertex&,
                        const RasterVertex&, PixelRect);

// notes 3.2's DDA.
template <class Fragments>
void stroke_dda(const RasterContext& context, const ScreenPrimitive& p, const RasterVertex& a,
                const RasterVertex& b, PixelRect clip) {
  draw_line(a, b, clip, plot_into<Fragments>(context, p));
}

// GL's line as llvmpipe draws it (llvmpipe/lines.h), in GL's window coordinates, attributes by
// llvmpipe's planes.
template <class Fragments>
void stroke_gl(const RasterContext& context, const ScreenPrimitive& p, const RasterVertex& a,
               const RasterVertex& b, PixelRect clip) {
  const int height = context.frame.height;
  const GlLine line(a.window, b.window);
  const LlvmpipeVaryings varyings(line, a, b, height);
  // The clip's rows counted from GL's window origin, the bottom.
  const PixelRect gl_clip{clip.x0, height - clip.y1, clip.x1, height - clip.y0};
  line.for_each_pixel(gl_clip, [&](int x, int gl_y) {
    const int y = height - 1 - gl_y;
    Fragments::write(context, x, y, p, varyings.at(x, y), pixel_centre(x, y));
  });
}

template <Stroke stroke>
void draw_line_primitive(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) {
  stroke(context, p, p.corners[0], p.corners[1], clip);
}

// Wireframe: a triangle's edges in the order the draw module's unfilled stage
// (draw_pipe_unfilled.c, lines) sends them on: v2 to v0, v0 to v1, v1 to v2.
template <Stroke stroke>
void draw_triangle_edges(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) {
  const auto& c = p.corners;
  for (int k = 0; k < 3; ++k) stroke(context, p, c[(k + 2) % 3], c[k], clip);
}

// notes 3.3: rakes.
template <class Fragments>
void fill_by_rakes(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) {
  const auto& c = p.corners;
  fill_triangle_rakes(c[0], c[1], c[2], clip, plot_into<Fragments>(context, p));
}

// GL's pixel centres (llvmpipe/coverage.h), attributes affine as the rakes', taken at the centre.
template <class Fragments>
void fill_by_pixel_centres(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) {
  const auto& c = p.corners;
  auto covered = [&](int x, int y, const RasterVertex& r) {
    Fragments::write(context, x, y, p, r.v, pixel_centre(x, y));
  };
  fill_triangle_pixel_centres(c[0], c[1], c[2], clip, covered);
}

// GL's pixel centres with the attributes as llvmpipe interpolates them (llvmpipe/varyings.h),
// from the window coordinates GL's own vertex stage made. As llvmpipe, the depth first: the
// other planes only where the depth test passes, and only those the shading reads.
template <class Fragments>
void fill_by_llvmpipe_planes(const RasterContext& context, const ScreenPrimitive& p,
                             PixelRect clip) {
  const auto& c = p.corners;
  const int height = context.frame.height;
  // The planes are set up at the first covered run: of a million triangles, many cover no pixel
  // centre in the tile.
  std::optional<LlvmpipeVaryings> planes;
  HeldFragments held;
  auto run = [&](int y, int first, int last) {
    if (!planes) planes.emplace(c, height, Fragments::components(p.surface));
    const LlvmpipeVaryings& varyings = *planes;
    Fragments::write_run(
        context, y, first, last, p,
        [&](int x) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return varyings.inverse_depth_at(x, y); },
        [&](int x) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return varyings.at(x, y); }, held);
  };
  for_each_covered_run(snapped_pixel_of_window(c[0].window, height),
                       snapped_pixel_of_window(c[1].window, height),
                       snapped_pixel_of_window(c[2].window, height), clip, run);
  Fragments::shade_held(context, p, held);
}

// ---- The fragment stage: the depth test and write, then the colour.

// notes 3.4.1's depth store: 1/|z| as it is (the `depth=window-z24` rule's: z24_depth).
float inverse_depth_as_is(float inverse_depth) { return inverse_depth; }

// notes 3.4.1: larger is nearer (1/|z|, or GL's window z as the projection maps it); a fragment
// no nearer than what the pixel holds (or NaN) is dropped.
bool passes_depth_test(float depth, float stored) { return depth > stored; }

// Perspective-correct attributes arrive times 1/w: divided back here (notes 3.3.1), in place (a
// Varyings is 19 floats, and GLM_FORCE_CTOR_INIT makes each copy a call). A flat surface's face
// values come from its first corner as they are (take_face_values).
PIPEDIFF_ALWAYS_INLINE void to_fragment_values(Varyings& v, const ScreenPrimitive& p) {
  if (v.one_over_w != 1.0f) scale(v, 1.0f / v.one_over_w);
  if (p.surface.flat) take_face_values(v, p.corners[0].v);
}

// The depth test, against the depth kept as `store_depth` stores it; the colour shaded at the
// pixel and converted to 8 bits by `to_rgba8` (the `colour` rule: truncate or round to even).
// write(): a fragment with every attribute at hand, for the stages below.
template <class Stage>
struct WritesWholeFragments {
  static void write(const RasterContext& context, int x, int y, const ScreenPrimitive& p,
                    const Varyings& v, glm::vec2 sample) {
    Stage::write_deferred(
        context, x, y, p, v.inverse_depth, [&]() -> const Varyings& { return v; }, sample);
  }
};

// write_deferred takes the depth alone and the rest of the attributes as a function, called only
// when the depth test passes; write takes them all.
template <float (*store_depth)(float), Rgba8 (*to_rgba8)(glm::vec3)>
struct FragmentStage : WritesWholeFragments<FragmentStage<store_depth, to_rgba8>> {
  // What write_deferred's attributes need hold: what the surface is shaded with.
  static std::uint32_t components(const Surface& surface) { return shaded_components(surface); }

  template <class Attributes>
  PIPEDIFF_ALWAYS_INLINE static void write_deferred(const RasterContext& context, int x, int y,
                                                    const ScreenPrimitive& p, float inverse_depth,
                                                    Attributes&& attributes,
                                                    glm::vec2 /*sample: the trace's*/) {
    const std::size_t i = context.frame.index(x, y);
    const float depth = store_depth(inverse_depth);
    if (passes_depth_test(depth, context.frame.depth[i])) keep(context, i, p, depth, attributes());
  }
  // A run of pixels [first, last] of row y (at most a tile wide), the depth and the attributes at
  // x given as functions: the run's depths stored as the rule stores them first, in a loop of its
  // own that the compiler vectorises (eight pixels at a time under the 24-bit store, with AVX2);
  // then each pixel as write_deferred has it, but that fragments lit per pixel wait in `held`
  // (across the primitive's runs: shade_held after the last).
  template <class DepthAt, class AttributesAt>
  static void write_run(const RasterContext& context, int y, int first, int last,
                        const ScreenPrimitive& p, DepthAt&& depth_at, AttributesAt&& attributes_at,
                        HeldFragments& held) {
    float depth[TileGrid::tile_size];
    const int count = last - first + 1;
    for (int i = 0; i < count; ++i) depth[i] = store_depth(depth_at(first + i));
    const std::size_t row = context.frame.index(first, y);
    for (int i = 0; i < count; ++i) {
      if (!passes_depth_test(depth[i], context.frame.depth[row + i])) continue;
      if (p.surface.lit_per_pixel) {
        hold(context, row + i, p, depth[i], attributes_at(first + i), held);
      } else {
        keep(context, row + i, p, depth[i], attributes_at(first + i));
      }
    }
  }

 private:
  // The fragment that passed the depth test at pixel i: its depth, its id and its colour.
  PIPEDIFF_ALWAYS_INLINE static void keep(const RasterContext& context, std::size_t i,
                                          const ScreenPrimitive& p, float depth,
                                          Varyings attributes) {
    Frame& frame = context.frame;
    frame.depth[i] = depth;
    frame.primitive[i] = p.id;
    to_fragment_values(attributes, p);
    frame.colour[i] = to_rgba8(
        shade_point(context.scene, context.lighting, context.rules, p.surface, attributes));
  }

  // A fragment lit per pixel (Phong) that passed the depth test at pixel i: its depth and id now,
  // its colour when `held` is full or the primitive is done (shade_held).
  PIPEDIFF_ALWAYS_INLINE static void hold(const RasterContext& context, std::size_t i,
                                          const ScreenPrimitive& p, float depth,
                                          const Varyings& attributes, HeldFragments& held) {
    Frame& frame = context.frame;
    frame.depth[i] = depth;
    frame.primitive[i] = p.id;
    to_fragment_values(*std::construct_at(&held.attributes[held.count], attributes), p);
    held.pixel[held.count++] = i;
    if (held.count == Lanes::count) shade_held(context, p, held);
  }

 public:
  // The colours of the held fragments, shaded Lanes::count at a time (shade_points) as llvmpipe's
  // shader runs eight; the same colours as keep's, bit for bit.
  static void shade_held(const RasterContext& context, const ScreenPrimitive& p,
                         HeldFragments& held) {
    if (held.count == 0) return;
    glm::vec3 colours[Lanes::count];
    shade_points(context.scene, context.lighting, context.rules, p.surface, held.attributes,
                 held.count, colours);
    for (int k = 0; k < held.count; ++k) context.frame.colour[held.pixel[k]] = to_rgba8(colours[k]);
    held.count = 0;
  }
};

// ---- A pixel's trace: the fragment stage above for one pixel, keeping every fragment that
// reaches it and what the latest one to pass the depth test was shaded from.

struct PixelTracer {
  PixelTrace trace;  // its pixel, the depth test's state and the history
  // The depth store and colour conversion FragmentStage has compiled in (pick_raster_stage).
  float (*store_depth)(float) = nullptr;
  Rgba8 (*to_rgba8)(glm::vec3) = nullptr;
  // The latest fragment to pass, described in full once the raster stage is done.
  const ScreenPrimitive* winner = nullptr;
  Varyings attributes;  // after the divide
  glm::vec2 sample{0.0f};
};

// FragmentStage's depth test and colour, bit for bit, at the tracer's pixel only: drawers of
// their own, so that a render runs none of this (one set of them: the depth store and colour
// conversion are the tracer's, called, not compiled in).
struct TracingFragmentStage : WritesWholeFragments<TracingFragmentStage> {
  // Every attribute: the trace shows them all.
  static std::uint32_t components(const Surface&) { return all_components; }

  template <class Attributes>
  static void write_deferred(const RasterContext& context, int x, int y, const ScreenPrimitive& p,
                             float inverse_depth, Attributes&& attributes, glm::vec2 sample) {
    PixelTracer& tracer = *context.tracer;
    PixelTrace& trace = tracer.trace;
    if (x != trace.x || y != trace.y) return;
    const float depth = tracer.store_depth(inverse_depth);
    const bool passed = passes_depth_test(depth, trace.depth);
    trace.history.push_back({p.id, depth, passed});
    if (!passed) return;
    trace.depth = depth;
    trace.primitive = p.id;
    tracer.winner = &p;
    tracer.attributes = attributes();
    to_fragment_values(tracer.attributes, p);
    tracer.sample = sample;
    trace.colour =
        shade_point(context.scene, context.lighting, context.rules, p.surface, tracer.attributes);
    trace.rgba = tracer.to_rgba8(trace.colour);
  }
  static void shade_held(const RasterContext&, const ScreenPrimitive&, HeldFragments&) {}
  template <class DepthAt, class AttributesAt>
  static void write_run(const RasterContext& context, int y, int first, int last,
                        const ScreenPrimitive& p, DepthAt&& depth_at, AttributesAt&& attributes_at,
                        HeldFragments& /*held: none, every fragment is shaded at once*/) {
    for (int x = first; x <= last; ++x) {
      write_deferred(
          context, x, y, p, depth_at(x), [&] { return attributes_at(x); }, pixel_centre(x, y));
    }
  }
};

// ---- Picking the strategies, once per render.

using DrawPrimitive = void (*)(const RasterContext&, const ScreenPrimitive&, PixelRect);

// The raster stage of one render: a strategy per kind of primitive.
struct RasterStage {
  DrawPrimitive triangle, line, point;

  void draw(const RasterContext& context, const ScreenPrimitive& p, PixelRect clip) const {
    switch (p.kind) {
      case ScreenPrimitive::Kind::triangle: triangle(context, p, clip); return;
      case ScreenPrimitive::Kind::line: line(context, p, clip); return;
      case ScreenPrimitive::Kind::point: point(context, p, clip); return;
    }
  }
};

// The `lines` rule picks the stroke; wireframe, `coverage` and `transform` the triangles' fill.
template <class Fragments>
RasterStage raster_stage_into(const RenderRequest& request) {
  const PipelineRules& rules = request.rules;
  const bool gl_lines = rules.lines == Lines::gl;
  RasterStage stage;
  stage.point = gl_lines ? draw_point_gl<Fragments> : draw_point<Fragments>;
  stage.line = gl_lines ? draw_line_primitive<stroke_gl<Fragments>>
                        : draw_line_primitive<stroke_dda<Fragments>>;
  if (request.wireframe) {
    stage.triangle = gl_lines ? draw_triangle_edges<stroke_gl<Fragments>>
                              : draw_triangle_edges<stroke_dda<Fragments>>;
  } else if (rules.coverage == Coverage::rakes) {
    stage.triangle = fill_by_rakes<Fragments>;
  } else if (rules.transform == Transform::matrix) {
    // Every triangle then comes with GL's own window coordinates, as llvmpipe sets up its planes.
    stage.triangle = fill_by_llvmpipe_planes<Fragments>;
  } else {
    stage.triangle = fill_by_pixel_centres<Fragments>;
  }
  return stage;
}

// The `depth` rule picks the depth store, `colour` the conversion to 8 bits (and so does
// trace_cpu_raster, for its tracer).
RasterStage pick_raster_stage(const RenderRequest& request) {
  const bool round_even = request.rules.colour_out == ColourOut::clamp_round_even;
  if (request.rules.depth == DepthRule::window_z24) {
    return round_even ? raster_stage_into<FragmentStage<z24_depth, to_rgba8_round_even>>(request)
                      : raster_stage_into<FragmentStage<z24_depth, to_rgba8_truncate>>(request);
  }
  return round_even
             ? raster_stage_into<FragmentStage<inverse_depth_as_is, to_rgba8_round_even>>(request)
             : raster_stage_into<FragmentStage<inverse_depth_as_is, to_rgba8_truncate>>(request);
}

// Where a render lights the scene (notes 5), as the `specular`, `falloff` and `ambient` rules
// say: in world space, or under `transform=matrix` in GL's eye coordinates (pipeline/eye_space.h),
// the meshes' points and normals and the lights carried there by the model-view, the eye at the
// origin.
class LightingSpace {
 public:
  LightingSpace(const Scene& scene, const PipelineRules& rules)
      : model_(world_lighting(scene, rules)) {
    if (rules.transform != Transform::matrix) return;
    const glm::mat4 world_to_eye = world_to_camera_matrix(scene.camera);
    eye_.emplace(world_to_eye);
    lights_ = eye_lights(scene.lights, world_to_eye);
    model_.lights = &lights_;
    model_.eye = glm::vec3(0.0f);
  }
  LightingSpace(const LightingSpace&) = delete;
  LightingSpace& operator=(const LightingSpace&) = delete;

  const LightingModel& model() const { return model_; }
  // GL's eye coordinates, or null in world space.
  const EyeSpace* eye() const { return eye_ ? &*eye_ : nullptr; }

 private:
  std::optional<EyeSpace> eye_;
  std::vector<Light> lights_;  // in eye coordinates
  LightingModel model_;
};

// ---- The stage loop of one render.
// `batches`: the vertex stage's output, in the storage the last frame left (run_vertex_stage).
Frame render_cpu_raster(const Scene& scene, const std::vector<WorldMesh>& worlds,
                        const RenderRequest& request, int threads,
                        std::vector<PrimitiveBatch>& batches) {
  Frame frame(request.width, request.height, to_rgba8_truncate(scene.settings.background), 0.0f);
  const LightingSpace space(scene, request.rules);
  const LightingModel& lighting = space.model();
  const RasterContext context{scene, request.rules, lighting, frame, point_pixels(request)};
  // The strategies, once: the raster stage's drawers with their depth store and colour out here,
  // the vertex stage by `transform` in run_vertex_stage.
  const RasterStage raster_stage = pick_raster_stage(request);

  // The vertex stage, once for every primitive, in batches binned by tile.
  const TileGrid grid(request.width, request.height, point_pixels(request));
  run_vertex_stage(scene, worlds, space.eye(), request, lighting, threads, &grid, batches);

  // The raster stage a tile at a time, the fragment stage as each pixel is drawn. A tile sees its
  // primitives in scene order and owns its pixels, so the picture is the same on any number of
  // threads, bit for bit.
  parallel_for(grid.count(), threads, [&](int tile) {
    const PixelRect clip = grid.rect(tile);
    for (const PrimitiveBatch& batch : batches) {
      batch.bins.for_each_in(
          tile, [&](std::uint32_t i) { raster_stage.draw(context, batch.primitives[i], clip); });
    }
  });
  return frame;
}

// ---- A pixel's trace, described once the raster stage has found the winner.

// The weights of the corners a, b, c at point s (notes 3.3's interpolation, read backwards): each
// corner's weight is the area of the triangle the other two make with s, over the whole area.
glm::vec3 barycentric(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 s) {
  auto twice_area = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) {
    return (double(q.x) - p.x) * (double(r.y) - p.y) - (double(q.y) - p.y) * (double(r.x) - p.x);
  };
  const double area = twice_area(a, b, c);  // 0 for a sliver: the weights are then NaN
  return {float(twice_area(s, b, c) / area), float(twice_area(a, s, c) / area),
          float(twice_area(a, b, s) / area)};
}

TracedAttributes traced_attributes(const Varyings& v) {
  return {v.inverse_depth, v.world,         v.normal,         v.uv,
          v.base,          v.diffuse_light, v.specular_light, v.one_over_w};
}

// Whether rule `id` acted on a pixel the trace's winner drew.
bool acted_on(RuleId id, const PixelTrace& trace, const RenderRequest& request) {
  using Kind = PixelTrace::Kind;
  const bool triangle = trace.kind == Kind::triangle || trace.kind == Kind::edge;
  const bool stroked =
      trace.kind == Kind::edge || trace.kind == Kind::line || trace.kind == Kind::point;
  switch (id) {
    case RuleId::coverage: return trace.kind == Kind::triangle;
    case RuleId::interpolation: return trace.kind != Kind::point;  // a point has one vertex
    case RuleId::near_plane:
    case RuleId::depth:
    case RuleId::colour_out:
    case RuleId::transform: return true;
    case RuleId::faces: return triangle;
    case RuleId::specular:
    case RuleId::falloff:
    case RuleId::ambient: return triangle;  // OBJ lines and points are unlit
    case RuleId::texture: return trace.textured;
    case RuleId::lines: return stroked;
    case RuleId::flat: return triangle && request.shading == Shading::flat;
    case RuleId::intersect: return false;  // a ray caster's
  }
  return false;
}

// Fills what the trace says of its winner beyond the colour and depth: where the sample lay, the
// attributes, the light and the rules.
void describe_winner(const PixelTracer& tracer, const Scene& scene, const RenderRequest& request,
                     const LightingModel& lighting, PixelTrace& trace) {
  const ScreenPrimitive& p = *tracer.winner;
  const Varyings& v = tracer.attributes;
  // Primitive ids: every instance's triangles first, then OBJ lines and points (run_vertex_stage).
  std::size_t triangles = 0;
  for (const Instance& instance : scene.instances)
    triangles += scene.meshes[instance.mesh].triangles.size();
  using Kind = PixelTrace::Kind;
  switch (p.kind) {
    case ScreenPrimitive::Kind::triangle:
      trace.kind = request.wireframe ? Kind::edge : Kind::triangle;
      trace.corner_count = 3;
      break;
    case ScreenPrimitive::Kind::line:
      // Under near=clip a wireframe triangle the near plane cuts comes as the lines of its
      // edges that are left.
      trace.kind = p.id < triangles ? Kind::edge : Kind::line;
      trace.corner_count = 2;
      break;
    case ScreenPrimitive::Kind::point:
      trace.kind = Kind::point;
      trace.corner_count = 1;
      break;
  }
  for (int k = 0; k < trace.corner_count; ++k) trace.corners[k] = p.corners[k].pixel;
  trace.sample = tracer.sample;
  if (trace.corner_count == 3) {
    trace.barycentric =
        barycentric(trace.corners[0], trace.corners[1], trace.corners[2], trace.sample);
  }
  trace.attributes = traced_attributes(v);

  const Material& material = *p.surface.material;
  trace.material = material.name;
  trace.lit_per_pixel = p.surface.lit_per_pixel;
  trace.clamped_at_vertices = p.surface.clamped_at_vertices;
  trace.specular_colour = material.specular;
  trace.shininess = material.shininess;
  trace.ambient = lighting.ambient;
  trace.ambient_rule = lighting.ambient_rule;
  trace.textured = material.diffuse_texture >= 0;
  trace.texel = surface_texel(scene, request.rules, material, v);  // the lookup shade_point made
  if (trace.lit_per_pixel) {
    // notes 5.6: the light shade_point worked out here, light by light, from the one equation.
    const LightTerms light =
        light_point(lighting, v.world, v.normal, material.shininess, trace.lights);
    trace.diffuse_light = light.diffuse;
    trace.specular_light = light.specular;
  } else {
    // notes 5.5: lit at the vertices (flat, Gouraud), or unlit (OBJ lines and points).
    trace.diffuse_light = v.diffuse_light;
    trace.specular_light = v.specular_light;
  }
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (acted_on(rule.id, trace, request))
      trace.rules.push_back(rule.setting(rule.get(request.rules)));
  }
}

// The stages of render_cpu_raster for one pixel: the vertex stage as it runs, the raster stage
// for the pixel's row only, into a fragment stage that watches the pixel.
PixelTrace trace_cpu_raster(const Scene& scene, const std::vector<WorldMesh>& worlds,
                            const RenderRequest& request, int x, int y, int threads) {
  PixelTracer tracer;
  PixelTrace& trace = tracer.trace;
  trace.x = x;
  trace.y = y;
  // What the frame holds where nothing is drawn.
  trace.rgba = to_rgba8_truncate(scene.settings.background);
  trace.depth = 0.0f;
  // The depth store and colour conversion, as pick_raster_stage picks them.
  const PipelineRules& rules = request.rules;
  tracer.store_depth = rules.depth == DepthRule::window_z24 ? z24_depth : inverse_depth_as_is;
  tracer.to_rgba8 =
      rules.colour_out == ColourOut::clamp_round_even ? to_rgba8_round_even : to_rgba8_truncate;

  // The drawers read the frame's size only; the tracing stage writes no pixel of it.
  Frame size_only;
  size_only.width = request.width;
  size_only.height = request.height;
  const LightingSpace space(scene, request.rules);
  const LightingModel& lighting = space.model();
  const RasterContext context{scene,     request.rules,         lighting,
                              size_only, point_pixels(request), &tracer};
  const RasterStage raster_stage = raster_stage_into<TracingFragmentStage>(request);
  std::vector<PrimitiveBatch> batches;
  run_vertex_stage(scene, worlds, space.eye(), request, lighting, threads, nullptr, batches);
  const PixelRect row{0, y, request.width, y + 1};
  for (const PrimitiveBatch& batch : batches) {
    for (const ScreenPrimitive& p : batch.primitives) raster_stage.draw(context, p, row);
  }

  if (tracer.winner) describe_winner(tracer, scene, request, lighting, trace);
  return trace;
}

class CpuRasterRenderer final : public Renderer {
 public:
  CpuRasterRenderer(int threads, bool keep_primitives)
      : Renderer(cpu_raster_capabilities()), threads_(threads), keep_primitives_(keep_primitives) {}

 private:
  void on_load(const Scene&) override {
    worlds_.reset();
    batches_.clear();  // the last scene's primitives, and their storage
  }

  // The loaded scene's meshes in world space, made at the first render after a load.
  const std::vector<WorldMesh>& worlds(const Scene& scene) {
    if (!worlds_) {
      worlds_ = world_meshes(scene, threads_);
      ++counts_.geometry_builds;
    }
    return *worlds_;
  }
  Frame draw(const Scene& scene, const RenderRequest& request) override {
    Frame frame = render_cpu_raster(scene, worlds(scene), request, threads_, batches_);
    if (!keep_primitives_) batches_ = {};
    return frame;
  }
  std::optional<PixelTrace> on_trace(const Scene& scene, const RenderRequest& request, int x,
                                     int y) override {
    return trace_cpu_raster(scene, worlds(scene), request, x, y, threads_);
  }

  int threads_;
  bool keep_primitives_;
  std::optional<std::vector<WorldMesh>> worlds_;
  std::vector<PrimitiveBatch> batches_;  // the last frame's primitives: their storage is reused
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

std::unique_ptr<Renderer> make_cpu_raster_renderer(int threads, bool keep_primitives) {
  return std::make_unique<CpuRasterRenderer>(threads, keep_primitives);
}

}  // namespace pipediff
