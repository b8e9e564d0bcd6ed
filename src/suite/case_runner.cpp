// One suite case: its scene, each side's frame, the comparison and the outcome (case_runner.h).
#include "suite/case_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "base/error.h"
#include "base/input_file.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "compare/fail_reason.h"
#include "registry/registry.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"
#include "session/diff_folder.h"
#include "session/export_scene.h"
#include "session/render_options.h"
#include "suite/case_folder.h"
#include "suite/outside_command.h"
#include "sweep/random_view.h"

namespace pipediff {

// A command's output, as the case folder keeps it when the case does not pass.
struct CommandLog {
  std::string name;  // command-a.log, command-b.log; empty for a side that ran no command
  std::string text;
};

// A side as drawn: its frame (ids where it has them) and what reports say of it.
struct CaseRunner::Side {
  Frame frame;
  std::string label;  // the composite's panel label
  SideInfo info;
  bool missing = false;  // a golden that does not exist yet
  CommandLog log;
};

namespace {

// Thrown while drawing a side: the outcome it gives the case, and why.
struct CaseStop {
  CaseStop(Outcome outcome, std::string message, CommandLog log = {})
      : outcome(outcome), message(std::move(message)), log(std::move(log)) {}
  Outcome outcome;
  std::string message;
  CommandLog log;  // a failed command's output, for the case folder
};

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char ch : text) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

std::string describe_side(const SuiteSide& side, const std::string& pipeline,
                          const std::string& rules) {
  switch (side.kind) {
    case SuiteSide::Kind::golden: return "golden " + side.golden;
    case SuiteSide::Kind::command: return side.name + " (command, rules " + rules + ")";
    default: return pipeline + " (rules " + rules + ")";
  }
}

CaseFigures figures_of(const CompareResult& r) {
  CaseFigures f;
  f.width = r.width;
  f.height = r.height;
  f.max_abs = r.max_abs_overall;
  f.mean_abs = r.mean_abs;
  f.pixels_differing = r.pixels_differing;
  f.pixels_over_tolerance = r.pixels_over_tolerance;
  f.fraction_over_tolerance = r.fraction_over_tolerance;
  if (r.causes) {
    f.coverage = r.causes->coverage;
    f.visibility = r.causes->visibility;
    f.shading = r.causes->shading;
  }
  return f;
}

// Why the result fails the policy, the cause limits included; empty when it passes.
std::string policy_failure(const CompareResult& r, const SuitePolicy& policy) {
  std::string reason = fail_reason(r, policy.compare);
  auto limit = [&](const char* cause, std::optional<std::size_t> max, std::size_t count) {
    if (!max || count <= *max) return;
    reason += (reason.empty() ? "" : "; ") + std::string(cause) + ": " + std::to_string(count) +
              " pixels (limit " + std::to_string(*max) + ")";
  };
  if (r.causes) {
    limit("coverage", policy.max_coverage, r.causes->coverage);
    limit("visibility", policy.max_visibility, r.causes->visibility);
  }
  return reason;
}

std::string figures_line(const CompareResult& r) {
  char line[256];
  std::snprintf(line, sizeof line, "max_abs %d, %zu pixels differ (%.3f%%)", r.max_abs_overall,
                r.pixels_differing,
                100.0 * double(r.pixels_differing) / double(std::max(1, r.width * r.height)));
  std::string text = line;
  if (r.causes) {
    std::snprintf(line, sizeof line, "; coverage %zu, visibility %zu, shading %zu",
                  r.causes->coverage, r.causes->visibility, r.causes->shading);
    text += line;
  }
  return text;
}

std::string folder_name(const std::string& case_name) { return "cases/" + case_name; }

// An image a command wrote to {out} or {ids}: PNG, as the manifest's docs say, not whatever
// load_image would also read (a JPEG's loss would pass for a renderer's difference).
Image load_command_png(const std::string& path, const char* placeholder) {
  const std::string bytes = read_input_file(path, "a PNG image");
  if (!bytes.starts_with("\x89PNG")) {
    const bool jpeg = bytes.starts_with("\xFF\xD8");
    throw InputError(path, 0,
                     std::string(jpeg ? "is a JPEG image" : "is not a PNG image") + " (" +
                         placeholder + "); the command must write PNG there");
  }
  return load_image_from_memory(bytes, path);
}

// Adds what a command printed to a case folder before its commit.
void keep_logs(const OutputFolder& folder, std::initializer_list<const CommandLog*> logs) {
  for (const CommandLog* log : logs) {
    if (!log->name.empty()) folder.write(log->name, log->text);
  }
}

// A command that failed keeps what it printed in the case's folder. A folder that cannot be
// made for a reason of the case's own (a file of the user's in its place) is said in the
// message; a full disk stops the run (OutputError).
void keep_failed_command_log(const std::string& case_name, const CommandLog& log,
                             CaseResult& result, const std::string& out) {
  try {
    OutputFolder folder(out + "/" + folder_name(case_name));
    keep_logs(folder, {&log});
    folder.commit();
    result.folder = folder_name(case_name);
  } catch (const OutputError&) {
    throw;
  } catch (const InputError& e) {
    result.message += std::string("; its output could not be kept: ") + e.what();
  }
}

}  // namespace

std::vector<std::uint32_t> decode_id_image(const Image& ids, int width, int height,
                                           const std::string& path) {
  if (ids.width != width || ids.height != height) {
    throw InputError(path, 0,
                     "is " + std::to_string(ids.width) + "x" + std::to_string(ids.height) +
                         ", the colour image " + std::to_string(width) + "x" +
                         std::to_string(height) + ": an id image has the colour image's size");
  }
  std::vector<std::uint32_t> out(ids.pixels.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Rgba8 p = ids.pixels[i];
    const std::uint32_t id =
        std::uint32_t(p.r) | std::uint32_t(p.g) << 8 | std::uint32_t(p.b) << 16;
    out[i] = id == 0xffffffu ? Frame::no_primitive : id;
  }
  return out;
}

CaseRunner::CaseRunner(std::string manifest_folder, std::string out, int threads)
    : manifest_folder_(std::move(manifest_folder)), out_(std::move(out)), threads_(threads) {
  work_ = out_ + "/.work/" + std::to_string(getpid());
  std::filesystem::create_directories(work_);
}

CaseRunner::~CaseRunner() {
  std::error_code ignored;
  std::filesystem::remove_all(work_, ignored);
}

void CaseRunner::use_scene(const SuiteCase& c) {
  // A random view changes the camera and lights of its model: the next case loads afresh.
  const std::string key = c.random ? "random:" + c.scene : c.scene;
  if (key == scene_key_ && !c.random) return;
  if (key != scene_key_) {
    scene_key_.clear();
    RenderOptions options;
    options.scene = c.scene;
    scene_ = load_render_scene(options);
    scene_key_ = key;
    ++scene_generation_;
  }
}

Renderer& CaseRunner::renderer_for(const std::string& pipeline, const std::string& context) {
  const bool gl = find_pipeline(pipeline).gl_context;
  Loaded& loaded = renderers_[gl ? pipeline + "@" + context : pipeline];
  if (!loaded.renderer) loaded.renderer = create_renderer(pipeline, {context, threads_});
  if (loaded.generation != scene_generation_) {
    loaded.renderer->load(scene_);
    loaded.generation = scene_generation_;
  }
  return *loaded.renderer;
}

CaseRunner::Side CaseRunner::draw_side(const SuiteCase& c, const SuiteSide& side,
                                       const std::string& pipeline, const std::string& rules,
                                       const std::string& letter) {
  Side out;
  RenderOptions options;
  options.scene = c.scene;
  options.pipeline = side.kind == SuiteSide::Kind::pipeline ? pipeline : "cpu-raster";
  options.context = side.context.empty() ? c.context : side.context;
  options.rules = rules;
  options.shading = c.shading;
  options.size = c.size;
  options.wireframe = c.wireframe;

  if (side.kind == SuiteSide::Kind::golden) {
    if (!std::filesystem::exists(side.golden)) {
      out.missing = true;
      return out;
    }
    try {
      const Image image = load_image(side.golden);
      out.frame.width = image.width;
      out.frame.height = image.height;
      out.frame.colour = image.pixels;
    } catch (const InputError& e) {
      throw CaseStop{Outcome::internal_error, e.what()};
    }
    out.label = letter + ": golden " + std::filesystem::path(side.golden).filename().string();
    out.info.pipeline = "golden " + side.golden;
    return out;
  }

  PreparedSide prepared;
  try {
    prepared = prepare_side(options, scene_);
  } catch (const InputError& e) {
    throw CaseStop{Outcome::not_supported, e.what()};
  }
  out.info = {options.pipeline,
              options.context,
              describe_rules(prepared.request.rules),
              {},
              prepared.kept_rules,
              rule_settings(prepared.request.rules)};

  if (side.kind == SuiteSide::Kind::command) {
    // The outside renderer gets what cpu-raster would draw, as `pipediff export` writes it.
    const std::string scene_file = work_ + "/scene.json", image = work_ + "/out.png",
                      ids = work_ + "/ids.png", log = work_ + "/command.log";
    for (const std::string& stale : {image, ids}) std::filesystem::remove(stale);
    write_output_file(scene_file, export_scene_json(scene_, prepared.request, c.scene));
    std::string command = side.command;
    replace_all(command, "{scene}", quoted(std::filesystem::absolute(scene_file).string()));
    replace_all(command, "{out}", quoted(std::filesystem::absolute(image).string()));
    replace_all(command, "{ids}", quoted(std::filesystem::absolute(ids).string()));
    replace_all(command, "{width}", std::to_string(prepared.request.width));
    replace_all(command, "{height}", std::to_string(prepared.request.height));
    const CommandRun run = run_outside_command(command, manifest_folder_, log);
    // The whole output (up to its cap) goes in the case folder when the case does not pass.
    out.log = {command_log_names[letter == "A" ? 0 : 1],
               read_input_file(log, "the command's output")};
    const std::string kept = folder_name(c.name) + "/" + out.log.name;
    const std::string said = last_line_of(log);
    const std::string tail = (said.empty() ? "" : ": " + said) + " (its output: " + kept + ")";
    auto stop = [&](const std::string& what) {
      throw CaseStop{Outcome::internal_error, side.name + " " + what + tail, out.log};
    };
    const int status = run.status;
    if (WIFSIGNALED(status)) {
      stop("died of signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")");
    }
    if (WEXITSTATUS(status) != 0) stop("exited with status " + std::to_string(WEXITSTATUS(status)));
    if (!std::filesystem::exists(image)) stop("exited with status 0 but wrote no image to {out}");
    try {
      const Image colour = load_command_png(image, "{out}");
      out.frame.width = colour.width;
      out.frame.height = colour.height;
      out.frame.colour = colour.pixels;
      if (std::filesystem::exists(ids)) {
        out.frame.primitive =
            decode_id_image(load_command_png(ids, "{ids}"), colour.width, colour.height, ids);
      }
    } catch (const InputError& e) {
      stop(std::string("wrote no usable image: ") + e.what());
    }
    out.label = letter + ": " + side.name;
    out.info.pipeline = side.name;
    return out;
  }

  try {
    Renderer& renderer = renderer_for(options.pipeline, options.context);
    out.frame = renderer.render(prepared.request);
  } catch (const InputError& e) {
    throw CaseStop{Outcome::internal_error, e.what()};
  }
  out.info.device = out.frame.device;
  out.label = panel_label(letter.c_str(), options, out.frame);
  return out;
}

CaseResult CaseRunner::run(const SuiteCase& c) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult result;
  result.name = c.name;
  result.group = c.group;
  std::string a_pipeline = c.a.pipeline, b_pipeline = c.b.pipeline;
  std::string a_rules = c.a.rules.empty() ? c.rules : c.a.rules;
  std::string b_rules = c.b.rules.empty() ? c.rules : c.b.rules;
  try {
    try {
      use_scene(c);
    } catch (const InputError& e) {
      throw CaseStop{Outcome::internal_error, e.what()};
    }
    if (c.random) {
      // The conformance sweep's view of the model (sweep/random_view.h), against the GL
      // pipeline its generator picks.
      CaseLimits limits;
      if (c.random->frame) {
        const auto& f = *c.random->frame;
        limits.frame.add({f[0], f[1], f[2]});
        limits.frame.add({f[3], f[4], f[5]});
      } else {
        limits.frame = scene_stats(scene_).bounds;
      }
      limits.max_lights = c.random->max_lights;
      const PipelineCapabilities& fixed = find_pipeline("gl-fixed");
      limits.gl_fixed = std::all_of(
          scene_.materials.begin(), scene_.materials.end(),
          [&](const Material& material) { return fixed.draws_shininess(material.shininess); });
      const SweepCase view = random_case(c.random->seed, c.random->index, limits);
      apply_case(view, scene_);
      b_pipeline = view.pipeline;
      a_rules = b_rules = case_rules(view);
    }
    result.a = describe_side(c.a, a_pipeline, a_rules);
    result.b = describe_side(c.b, b_pipeline, b_rules);

    const Side a = draw_side(c, c.a, a_pipeline, a_rules, "A");
    const Side b = draw_side(c, c.b, b_pipeline, b_rules, "B");
    // A case that cannot compare keeps what it drew in its folder, where --update-goldens
    // takes a new golden from.
    auto keep_drawn = [&] {
      OutputFolder folder(out_ + "/" + folder_name(c.name));
      if (!a.missing) save_png(folder, "a.png", a.frame.image());
      if (!b.missing) save_png(folder, "b.png", b.frame.image());
      keep_logs(folder, {&a.log, &b.log});
      folder.commit();
      result.folder = folder_name(c.name);
    };
    if (a.missing || b.missing) {
      keep_drawn();
      throw CaseStop{Outcome::fail, "the golden " + (a.missing ? c.a : c.b).golden +
                                        " does not exist: --update-goldens writes it"};
    }
    for (const Side* side : {&a, &b}) {
      const std::string& version = side->frame.device.version;
      if (version.empty()) continue;
      result.gl_version = version;
      if (!c.gl_version.empty() && version.find(c.gl_version) == std::string::npos) {
        throw CaseStop{Outcome::fail, "drawn on " + version + " (" + side->frame.device.renderer +
                                          "); this manifest's figures belong to " + c.gl_version +
                                          ": measure them again"};
      }
    }
    if (a.frame.width != b.frame.width || a.frame.height != b.frame.height) {
      keep_drawn();
      throw CaseStop{Outcome::fail, "B is " + std::to_string(b.frame.width) + "x" +
                                        std::to_string(b.frame.height) + ", A is " +
                                        std::to_string(a.frame.width) + "x" +
                                        std::to_string(a.frame.height)};
    }
    const CompareResult r = compare(a.frame, b.frame, c.policy.compare);
    result.figures = figures_of(r);
    const std::string failure = policy_failure(r, c.policy);
    if (failure.empty()) {
      result.outcome = Outcome::pass;
      result.message = figures_line(r);
    } else if (c.warn &&
               policy_failure(compare(a.frame, b.frame, c.warn->compare), *c.warn).empty()) {
      result.outcome = Outcome::quality_warning;
      result.message = failure + " (within the warn policy)";
    } else {
      result.outcome = Outcome::fail;
      result.message = failure;
    }
    if (result.outcome != Outcome::pass) {
      OutputFolder folder(out_ + "/" + folder_name(c.name));
      write_diff_folder(folder, {a.frame, a.label, a.info}, {b.frame, b.label, b.info}, r,
                        c.policy.compare, c.scene);
      keep_logs(folder, {&a.log, &b.log});
      folder.commit();
      result.folder = folder_name(c.name);
    }
  } catch (const CaseStop& stop) {
    result.outcome = stop.outcome;
    result.message = stop.message;
    if (!stop.log.name.empty()) keep_failed_command_log(c.name, stop.log, result, out_);
  } catch (const OutputError&) {
    throw;  // the run's outputs cannot be written: not this case's outcome (worker_main)
  } catch (const InputError& e) {
    result.outcome = Outcome::internal_error;
    result.message = e.what();
  } catch (const std::exception& e) {
    result.outcome = Outcome::internal_error;
    result.message = std::string("internal error: ") + e.what();
  }
  result.message = clipped(result.message, max_case_message_bytes);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace pipediff
