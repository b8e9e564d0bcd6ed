// One random case of a conformance sweep: a view of a model as a user might set it up. A camera
// on a sphere around the model's bounds, one or more lights, an ambient level, an image size, a
// shading mode, culling and the GL pipeline to draw it against cpu-raster. Drawn from the sweep's
// seed and the case's index alone (random.h), so any case can be drawn again by itself.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "pipeline/rules.h"
#include "scene/scene.h"
#include "scene/scene_info.h"

namespace pipediff {

struct SweepCase {
  int index = 0;
  std::string pipeline;  // gl-shader or gl-fixed, drawn against cpu-raster
  Shading shading = Shading::gouraud;
  Faces faces = Faces::all;
  glm::vec3 position{0.0f}, look_at{0.0f};
  float focal_length = 1.0f, plane_height = 1.0f;
  std::vector<Light> lights;  // attenuation as a scene file without one gets it
  float ambient = 0.0f;
  int width = 256, height = 256;
  bool round_values = false;  // the ambient and the light colours as users write them
};

// What the generator may choose from for one model.
struct CaseLimits {
  Bounds frame;          // the part of the model that every view keeps in the picture
  int max_lights = 2;    // 1 to max_lights lights
  bool gl_fixed = true;  // gl-fixed is one of the pipelines to draw against (it draws the model)
};

// Elevation within +-60 degrees, 1.6 to 4 radii from the frame's centre, the target jittered by
// up to a quarter radius; a focal length of 0.05 to 2 radii (log-uniform) and a plane height
// that keeps the bounding sphere inside the picture with 2% to 50% to spare; lights 1.2 to 4
// radii away, coloured, lighting the centre at 1 to 4 under the notes' falloff; ambient 0 to
// 0.3; 160 to 480 pixels a side; flat, Gouraud or (gl-shader) Phong; faces all or cull-back.
// Half the cases then take round values instead (round_values): an ambient of 0, 0.1, 0.2,
// 0.3, 0.125 or 0.25, and light colours that are white, tenths (0.4 to 1) or bytes (102/255 to
// 1), a third of the lights each. Users write such values, and lit colours land on rounding ties
// there (0.1 x 255 = 25.5), which continuous draws never reach. They come from a stream of their
// own: the rest of a case is the same with or without them.
SweepCase random_case(std::uint64_t seed, int index, const CaseLimits& limits);

// Sets the scene's camera, lights and render settings to the case's, as loading the case's
// scene file (case_scene_json) would.
void apply_case(const SweepCase& c, Scene& scene);

// The rules both sides are asked for: "gl", or "gl,faces=cull-back".
std::string case_rules(const SweepCase& c);

}  // namespace pipediff
