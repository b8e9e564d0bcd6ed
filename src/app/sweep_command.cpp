// pipediff sweep: random views of many models, cpu-raster against GL under the `gl` rules, held
// to the 1-step target; a table at the end, and each failing case as a scene file with the
// one command that draws it again.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "base/warnings.h"
#include "commands.h"
#include "registry/registry.h"
#include "sweep/case_scene.h"
#include "sweep/sweep.h"

namespace pipediff {
namespace {

struct SweepCommandOptions {
  std::vector<std::string> models{"all"};
  int cases = 100;
  std::uint64_t seed = 1;
  std::string context = "egl";
  int threads = 0;
  std::string out;
};

// A progress line on a terminal, redrawn in place; elsewhere (CI logs) a line each tenth.
std::function<void(int, int, std::size_t)> progress_line() {
  if (quiet()) return {};
  const bool terminal = isatty(fileno(stderr));
  return [terminal](int done, int total, std::size_t failing) {
    if (terminal) {
      std::fprintf(stderr, "\rsweep: %d/%d cases, %zu failing", done, total, failing);
      if (done == total) std::fprintf(stderr, "\n");
    } else if (done == total || done % std::max(1, total / 10) == 0) {
      std::fprintf(stderr, "sweep: %d/%d cases, %zu failing\n", done, total, failing);
    }
  };
}

std::string case_folder(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "failures/case-%04d", index);
  return name;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Random views of many models, cpu-raster against gl-shader and gl-fixed under the gl "
      "rules, held to the 1-step target (no coverage or visibility difference, max_abs <= 1, "
      "at most 0.1% of pixels); half the cases take round values as users write them (an "
      "ambient in tenths or eighths, light colours white, in tenths or in bytes)");
  auto o = std::make_shared<SweepCommandOptions>();
  command
      ->add_option("--models", o->models,
                   "models: built-in names, .obj or .json files, or the sets builtin, assimp, "
                   "bunny, generated and all")
      ->capture_default_str();
  command->add_option("--cases", o->cases, "how many random views")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command->add_option("--seed", o->seed, "the seed: the same seed draws the same cases")
      ->capture_default_str();
  command->add_option("--context", o->context, "GL context: egl or osmesa")->capture_default_str();
  command
      ->add_option("--threads", o->threads,
                   "threads to draw on, for cpu-raster and llvmpipe alike (default: the machine's "
                   "cores)")
      ->check(CLI::Range(1, 256));
  command
      ->add_option("--out", o->out,
                   "folder for summary.txt, sweep.json, the generated models and, per failing "
                   "case, failures/case-N/scene.json and command.txt")
      ->required();

  return {command, [o]() {
            check_renderer_options({o->context});
            OutputFolder out(o->out);  // before drawing, so a bad --out fails at once
            std::vector<std::string> left_out;
            const std::string models_folder = out.file("models");
            std::filesystem::create_directory(models_folder);
            SweepOptions options;
            options.models = resolve_sweep_models(o->models, models_folder, left_out);
            options.cases = o->cases;
            options.seed = o->seed;
            options.context = o->context;
            options.threads = o->threads;
            options.progress = progress_line();
            SweepResult result = run_sweep(options);
            result.left_out = left_out;

            for (const CaseOutcome& c : result.cases) {
              if (c.failure == Failure::none) continue;
              const std::string folder = case_folder(c.view.index);
              std::filesystem::create_directories(out.file(folder));
              const SweepModel& model = result.models[std::size_t(c.model)];
              out.write(folder + "/scene.json",
                        case_scene_json(
                            model.spec, c.view, out.file(folder + "/scene.json"), out.staging(),
                            "pipediff sweep --seed " + std::to_string(result.seed) + ": case " +
                                std::to_string(c.view.index) + " of " + model.name));
              const std::string final_folder = o->out + "/" + folder;
              out.write(
                  folder + "/command.txt",
                  case_diff_command(c.view, final_folder + "/scene.json", final_folder + "/diff") +
                      "\n");
            }
            // The generated models' specs name the folder they will be in, not the staging one.
            for (SweepModel& model : result.models) {
              if (model.spec.starts_with(out.staging() + "/")) {
                model.spec = o->out + model.spec.substr(out.staging().size());
              }
            }
            const std::string summary = sweep_summary(result);
            out.write("summary.txt", summary);
            out.write("sweep.json", sweep_json(result));
            out.commit();

            std::printf("%s", summary.c_str());
            const std::size_t failing = result.failing();
            if (failing) {
              std::printf(
                  "\n%zu failing cases: each has %s/failures/case-N/scene.json and "
                  "command.txt (the diff that shows it)\n",
                  failing, o->out.c_str());
            }
            if (!quiet()) std::printf("wrote %s/summary.txt, sweep.json\n", o->out.c_str());
            return failing ? 1 : 0;
          }};
}

}  // namespace pipediff
