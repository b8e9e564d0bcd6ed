// Running a sweep and summing it up (sweep.h).
#include "sweep/sweep.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/warnings.h"
#include "registry/registry.h"
#include "scene/scene_file.h"

namespace pipediff {
namespace {

Failure failure_of(const CompareResult& r) {
  if (r.causes && r.causes->coverage) return Failure::coverage;
  if (r.causes && r.causes->visibility) return Failure::visibility;
  if (r.max_abs_overall > 1) return Failure::shading;
  if (!meets_one_step_target(r)) return Failure::spread;
  return Failure::none;
}

// Orders failing cases from the worst: the larger step, then the larger share of pixels.
bool worse(const CaseOutcome& a, const CaseOutcome& b) {
  if (a.max_abs != b.max_abs) return a.max_abs > b.max_abs;
  return a.fraction > b.fraction;
}

std::string describe_case(const SweepResult& result, const CaseOutcome& c) {
  return "case " + std::to_string(c.view.index) + " (" + result.models[c.model].name + ", " +
         c.view.pipeline + ", " + shading_name(c.view.shading) +
         (c.view.faces == Faces::cull_back ? ", cull-back" : "") + ")";
}

}  // namespace

bool meets_one_step_target(const CompareResult& r) {
  const bool covered_alike = !r.causes || (r.causes->coverage == 0 && r.causes->visibility == 0);
  return covered_alike && r.max_abs_overall <= 1 &&
         double(r.pixels_differing) <= 0.001 * double(r.width) * double(r.height);
}

std::string_view failure_name(Failure failure) {
  constexpr std::string_view names[] = {"none",       "error",   "coverage",
                                        "visibility", "shading", "spread"};
  return names[int(failure)];
}

std::size_t SweepResult::failing() const {
  return std::size_t(std::count_if(
      cases.begin(), cases.end(), [](const CaseOutcome& c) { return c.failure != Failure::none; }));
}

SweepResult run_sweep(const SweepOptions& options) {
  SweepResult result;
  result.seed = options.seed;
  result.models = options.models;
  if (options.models.empty()) throw InputError("a sweep needs at least one model");
  if (options.cases < 1) throw InputError("--cases: a sweep needs at least one case");

  // The three renderers live for the whole sweep; each model is loaded into them in turn.
  const RendererOptions made{options.context, options.threads};
  std::unique_ptr<Renderer> cpu = create_renderer("cpu-raster", made);
  std::unique_ptr<Renderer> shader = create_renderer("gl-shader", made);
  std::unique_ptr<Renderer> fixed = create_renderer("gl-fixed", made);

  const int model_count = int(options.models.size());
  result.cases.resize(std::size_t(options.cases));
  int done = 0;
  std::size_t failing = 0;
  for (int m = 0; m < model_count && m < options.cases; ++m) {
    const SweepModel& model = options.models[std::size_t(m)];
    Scene scene;
    {
      WarningCapture quiet;  // said once when the models were resolved
      scene = load_scene(model.spec);
    }
    CaseLimits limits;
    limits.frame = model.frame ? *model.frame : scene_stats(scene).bounds;
    limits.max_lights = model.max_lights;
    // A model gl-fixed cannot draw as given goes to gl-shader only.
    limits.gl_fixed =
        std::all_of(scene.materials.begin(), scene.materials.end(), [&](const Material& material) {
          return fixed->capabilities().draws_shininess(material.shininess);
        });
    cpu->load(scene);
    shader->load(scene);
    {
      WarningCapture quiet;  // what gl-fixed cannot draw as given goes to gl-shader (above)
      fixed->load(scene);
    }

    for (int index = m; index < options.cases; index += model_count) {
      CaseOutcome& outcome = result.cases[std::size_t(index)];
      outcome.view = random_case(options.seed, index, limits);
      outcome.model = m;
      apply_case(outcome.view, scene);
      Renderer& gl = outcome.view.pipeline == "gl-fixed" ? *fixed : *shader;
      const std::string rules = case_rules(outcome.view);
      try {
        RenderRequest request = request_from_scene(scene);
        request.rules = fit_rules(rules, cpu->capabilities()).rules;
        const Frame a = cpu->render(request);
        request.rules = fit_rules(rules, gl.capabilities()).rules;
        const Frame b = gl.render(request);
        if (result.gl_version.empty()) {
          result.gl_version = b.device.version;
          result.gl_renderer = b.device.renderer;
        }
        const CompareResult r = compare(a, b, ComparePolicy{});
        outcome.max_abs = r.max_abs_overall;
        outcome.differing = r.pixels_differing;
        outcome.fraction = double(r.pixels_differing) / double(r.width * r.height);
        if (r.causes) {
          outcome.coverage = r.causes->coverage;
          outcome.visibility = r.causes->visibility;
          outcome.shading = r.causes->shading;
        }
        outcome.failure = failure_of(r);
      } catch (const InputError& e) {
        outcome.failure = Failure::error;
        outcome.error = e.what();
      }
      if (outcome.failure != Failure::none) ++failing;
      if (options.progress) options.progress(++done, options.cases, failing);
    }
  }
  return result;
}

std::string sweep_summary(const SweepResult& result) {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "sweep: seed %llu, %zu cases over %zu models, against %s (%s)\n",
                (unsigned long long)result.seed, result.cases.size(), result.models.size(),
                result.gl_version.c_str(), result.gl_renderer.c_str());
  text += line;
  text += "target: no coverage or visibility difference, max_abs <= 1, at most 0.1% of pixels\n\n";
  std::snprintf(line, sizeof line, "%-28s %6s %6s %8s %10s\n", "model", "cases", "pass", "max_abs",
                "differing");
  text += line;
  auto row = [&](const std::string& name, auto&& in_row) {
    std::size_t cases = 0, pass = 0;
    int max_abs = 0;
    double fraction = 0.0;
    for (const CaseOutcome& c : result.cases) {
      if (!in_row(c)) continue;
      ++cases;
      pass += c.failure == Failure::none;
      max_abs = std::max(max_abs, c.max_abs);
      fraction = std::max(fraction, c.fraction);
    }
    if (cases == 0) return;
    std::snprintf(line, sizeof line, "%-28s %6zu %6zu %8d %9.3f%%\n", name.c_str(), cases, pass,
                  max_abs, 100.0 * fraction);
    text += line;
  };
  for (std::size_t m = 0; m < result.models.size(); ++m) {
    row(result.models[m].name, [&](const CaseOutcome& c) { return c.model == int(m); });
  }
  row("all", [](const CaseOutcome&) { return true; });
  row("  with round values", [](const CaseOutcome& c) { return c.view.round_values; });

  text +=
      "\nfailing cases by cause (the first of: error, coverage, visibility, shading > 1 "
      "step, spread over 0.1%)\n";
  std::snprintf(line, sizeof line, "%-12s %6s  %s\n", "cause", "cases", "worst");
  text += line;
  for (Failure f : {Failure::error, Failure::coverage, Failure::visibility, Failure::shading,
                    Failure::spread}) {
    const CaseOutcome* worst = nullptr;
    std::size_t count = 0;
    for (const CaseOutcome& c : result.cases) {
      if (c.failure != f) continue;
      ++count;
      if (!worst || worse(c, *worst)) worst = &c;
    }
    std::string what = "-";
    if (worst) {
      what = describe_case(result, *worst);
      if (f == Failure::error) {
        what += ": " + worst->error;
      } else {
        std::snprintf(line, sizeof line, ": max_abs %d on %.3f%% (coverage %zu, visibility %zu)",
                      worst->max_abs, 100.0 * worst->fraction, worst->coverage, worst->visibility);
        what += line;
      }
    }
    std::snprintf(line, sizeof line, "%-12s %6zu  %s\n", std::string(failure_name(f)).c_str(),
                  count, what.c_str());
    text += line;
  }
  if (!result.left_out.empty()) {
    text += "\nleft out (" + std::to_string(result.left_out.size()) + "):\n";
    for (const std::string& why : result.left_out) text += "  " + why + "\n";
  }
  return text;
}

std::string sweep_json(const SweepResult& result) {
  using json = nlohmann::ordered_json;
  json out;
  out["seed"] = result.seed;
  out["gl_version"] = result.gl_version;
  out["gl_renderer"] = result.gl_renderer;
  out["models"] = json::array();
  for (const SweepModel& m : result.models)
    out["models"].push_back({{"name", m.name}, {"spec", m.spec}});
  out["left_out"] = result.left_out;
  out["cases"] = json::array();
  for (const CaseOutcome& c : result.cases) {
    json j = {{"index", c.view.index},
              {"model", result.models[c.model].name},
              {"pipeline", c.view.pipeline},
              {"shading", shading_name(c.view.shading)},
              {"rules", case_rules(c.view)},
              {"width", c.view.width},
              {"height", c.view.height},
              {"lights", c.view.lights.size()},
              {"round_values", c.view.round_values},
              {"pass", c.failure == Failure::none},
              {"failure", failure_name(c.failure)},
              {"max_abs", c.max_abs},
              {"pixels_differing", c.differing},
              {"coverage", c.coverage},
              {"visibility", c.visibility},
              {"shading_pixels", c.shading}};
    if (!c.error.empty()) j["error"] = c.error;
    out["cases"].push_back(j);
  }
  return out.dump(1) + "\n";
}

}  // namespace pipediff
