// The table of pipelines. GL pipelines join it when the GL half of pipediff is built.
#include "pipelines.h"

#include "error.h"
#include "raster/cpu_raster.h"

namespace pipediff {

const std::vector<Pipeline>& pipelines() {
  static const std::vector<Pipeline> table = {
      {"cpu-raster", "the notes' rasteriser (sections 2, 3, 5)", cpu_raster_supports,
       [](Shading) { return true; }, render_cpu_raster},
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
