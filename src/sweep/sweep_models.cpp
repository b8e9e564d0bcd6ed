// Resolving a sweep's models (sweep_models.h).
#include "sweep/sweep_models.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "base/error.h"
#include "base/warnings.h"
#include "scene/scene_file.h"
#include "sweep/generated_models.h"

namespace pipediff {
namespace fs = std::filesystem;
namespace {

std::string stem(const std::string& spec) { return fs::path(spec).stem().string(); }

SweepModel model_of(std::string name, std::string spec) {
  SweepModel model;
  model.name = std::move(name);
  model.spec = std::move(spec);
  return model;
}

std::vector<std::string> assimp_objs() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(assimp_models_dir(), ec)) {
    if (entry.path().extension() == ".obj") files.push_back(entry.path().string());
  }
  if (ec || files.empty()) {
    throw InputError(assimp_models_dir(), 0,
                     "no OBJ files of assimp-testmodels here: run scripts/setup.sh, or set "
                     "PIPEDIFF_ASSIMP_DIR");
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Why a model cannot be swept, or empty when it can.
std::string unusable(const std::string& spec) {
  try {
    WarningCapture quiet;  // the corpus's own oddities are not the sweep's business
    const SceneStats stats = scene_stats(load_scene(spec));
    if (stats.triangles == stats.degenerate_triangles && stats.lines == 0 && stats.points == 0) {
      return "nothing to draw";
    }
    return {};
  } catch (const InputError& e) {
    return e.what();
  }
}

}  // namespace

std::string assimp_models_dir() {
  if (const char* dir = std::getenv("PIPEDIFF_ASSIMP_DIR"); dir && *dir) return dir;
  return "/usr/share/assimp/models/OBJ";
}

std::vector<SweepModel> resolve_sweep_models(const std::vector<std::string>& names,
                                             const std::string& generated_folder,
                                             std::vector<std::string>& left_out) {
  std::vector<SweepModel> models;
  auto add = [&](SweepModel model) {
    for (const SweepModel& m : models) {
      if (m.spec == model.spec) return;
    }
    models.push_back(std::move(model));
  };
  for (const std::string& name : names) {
    const bool all = name == "all";
    if (all || name == "builtin") {
      for (const std::string& scene : builtin_scene_names()) add(model_of(scene, scene));
    }
    if (all || name == "assimp") {
      for (const std::string& file : assimp_objs()) {
        const std::string why = unusable(file);
        if (why.empty()) {
          add(model_of(stem(file), file));
        } else {
          left_out.push_back(stem(file) + ": " + why);
        }
      }
    }
    if (all || name == "bunny") {
      const std::string bunny = PIPEDIFF_MODELS_DIR "/bunny-58k.obj";
      if (!fs::exists(bunny)) throw InputError(bunny, 0, "missing: scripts/setup.sh makes it");
      add(model_of("bunny-58k", bunny));
    }
    if (all || name == "generated") {
      for (const GeneratedModel& g : write_generated_models(generated_folder)) {
        SweepModel model = model_of(g.name, g.file);
        model.frame = g.frame;
        model.max_lights = g.max_lights;
        add(model);
      }
    }
    if (!all && name != "builtin" && name != "assimp" && name != "bunny" && name != "generated") {
      const std::string why = unusable(name);
      if (!why.empty()) throw InputError("--models " + name + ": " + why);
      add(model_of(stem(name), name));
    }
  }
  return models;
}

}  // namespace pipediff
