// The table of pipelines, by the names of DESIGN.md.
#include "registry/registry.h"

#include "base/error.h"
#include "fixed/gl_fixed.h"
#include "raster/cpu_raster.h"
#include "raytrace/cpu_ray.h"
#include "shader/gl_shader.h"

namespace pipediff {

const std::vector<Pipeline>& pipelines() {
  static const std::vector<Pipeline> table = {
      {"cpu-raster", "the notes' rasteriser (sections 2, 3, 5)", cpu_raster_supports,
       [](Shading) { return true; }, "", render_cpu_raster},
      {"cpu-ray", "the notes' ray caster (section 4) with the same lighting; --shadows",
       cpu_ray_supports, [](Shading) { return true; }, "", render_cpu_ray},
      {"gl-shader", "OpenGL 3.3 core, GLSL: the notes' projection, Gouraud and Phong",
       gl_shader_supports, [](Shading) { return true; }, "", render_gl_shader},
      {"gl-fixed", "OpenGL 2.1 fixed function: glLight, glMaterial, glShadeModel",
       gl_fixed_supports, gl_fixed_can_shade,
       "fixed-function GL lights vertices, not pixels: use --shading gouraud or gl-shader",
       render_gl_fixed},
  };
  return table;
}

const Pipeline& find_pipeline(const std::string& name) {
  std::string names;
  for (const Pipeline& p : pipelines()) {
    if (p.name == name) return p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw InputError("unknown pipeline '" + name + "'; this build has " + names);
}

}  // namespace pipediff
