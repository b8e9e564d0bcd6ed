// Reading a suite manifest and expanding its groups into cases (manifest.h, docs/suite.md).
#include "suite/manifest.h"

#include <fnmatch.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/input_file.h"
#include "base/json_input.h"
#include "base/output_file.h"
#include "base/warnings.h"
#include "registry/registry.h"
#include "scene/scene_file.h"
#include "sweep/sweep_models.h"

namespace pipediff {
namespace {

using nlohmann::json;

// Errors name the file and the key they are about: "groups[2].b: ...".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file_, 0, where + ": " + what);
  }

  void only_keys(const json& object, const std::string& where,
                 std::initializer_list<const char*> keys) const {
    if (!object.is_object()) fail(where, "must be an object");
    for (const auto& item : object.items()) {
      const std::string& key = item.key();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
        std::string known;
        for (const char* k : keys) known += (known.empty() ? "" : ", ") + std::string(k);
        fail(where, "unknown key '" + key + "' (known: " + known + ")");
      }
    }
  }

  std::string string(const json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "must be a string");
    return value.get<std::string>();
  }

  // A string or an array of strings.
  std::vector<std::string> strings(const json& value, const std::string& where) const {
    if (value.is_string()) return {value.get<std::string>()};
    if (!value.is_array() || value.empty()) fail(where, "must be a string or a non-empty array");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      out.push_back(string(value[i], where + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  double number(const json& value, const std::string& where, double low, double high) const {
    if (!value.is_number()) fail(where, "must be a number");
    const double v = value.get<double>();
    if (!(v >= low && v <= high)) {
      fail(where, "must be " + format(low) + " to " + format(high) + ", not " + format(v));
    }
    return v;
  }

  int integer(const json& value, const std::string& where, int low, int high) const {
    const double v = number(value, where, low, high);
    if (v != double(int(v))) fail(where, "must be a whole number");
    return int(v);
  }

  bool boolean(const json& value, const std::string& where) const {
    if (!value.is_boolean()) fail(where, "must be true or false");
    return value.get<bool>();
  }

  const std::string& file() const { return file_; }

 private:
  static std::string format(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s;
  }
  std::string file_;
};

// Policies nest: a group's keys override the manifest's, a case's the group's.
json merged(json base, const json& over) {
  if (over.is_object()) {
    for (const auto& [key, value] : over.items()) base[key] = value;
  }
  return base;
}

SuitePolicy parse_policy(const Reader& r, const json& p, const std::string& where) {
  r.only_keys(p, where,
              {"kind", "tolerance", "max_fraction", "hard_fail", "radius", "include_alpha",
               "max_coverage", "max_visibility"});
  SuitePolicy policy;
  ComparePolicy& c = policy.compare;
  if (p.contains("kind")) {
    const std::string kind = r.string(p["kind"], where + ".kind");
    if (!policy_kind_named(kind, c.kind)) r.fail(where + ".kind", unknown_policy(kind));
  }
  if (p.contains("tolerance"))
    c.tolerance = r.integer(p["tolerance"], where + ".tolerance", 0, 255);
  if (p.contains("max_fraction")) {
    c.max_fraction = r.number(p["max_fraction"], where + ".max_fraction", 0.0, 1.0);
  }
  if (p.contains("hard_fail"))
    c.hard_fail = r.integer(p["hard_fail"], where + ".hard_fail", 1, 256);
  if (p.contains("radius")) c.radius = r.integer(p["radius"], where + ".radius", 0, 64);
  if (p.contains("include_alpha")) {
    c.include_alpha = r.boolean(p["include_alpha"], where + ".include_alpha");
  }
  if (p.contains("max_coverage")) {
    policy.max_coverage =
        std::size_t(r.number(p["max_coverage"], where + ".max_coverage", 0, 1e15));
  }
  if (p.contains("max_visibility")) {
    policy.max_visibility =
        std::size_t(r.number(p["max_visibility"], where + ".max_visibility", 0, 1e15));
  }
  return policy;
}

// A name part: letters, digits and _+=- only, so that names work as file names, globs and the
// baseline's CSV fields. A rules spec's commas become '+'.
std::string name_part(std::string text) {
  for (char& ch : text) {
    if (ch == ',') ch = '+';
    if (!(std::isalnum((unsigned char)ch) || ch == '_' || ch == '+' || ch == '=' || ch == '-')) {
      ch = '_';
    }
  }
  return text;
}

// A scene's part of a case name: a built-in name, or a file's stem.
std::string scene_part(const std::string& scene) {
  return name_part(std::filesystem::path(scene).stem().string());
}

bool is_builtin(const std::string& spec) {
  return spec.find('/') == std::string::npos && spec.find('.') == std::string::npos;
}

std::string from_folder(const std::string& folder, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(folder) / path).lexically_normal().string();
}

SuiteSide parse_side(const Reader& r, const json& value, const std::string& where,
                     const std::string& folder) {
  SuiteSide side;
  if (value.is_string()) {
    side.pipeline = value.get<std::string>();
  } else {
    r.only_keys(value, where, {"pipeline", "rules", "context", "golden", "command", "name"});
    const int kinds = int(value.contains("pipeline")) + int(value.contains("golden")) +
                      int(value.contains("command"));
    if (kinds != 1) r.fail(where, "give exactly one of pipeline, golden or command");
    if (value.contains("pipeline"))
      side.pipeline = r.string(value["pipeline"], where + ".pipeline");
    if (value.contains("golden")) {
      side.kind = SuiteSide::Kind::golden;
      side.golden = from_folder(folder, r.string(value["golden"], where + ".golden"));
    }
    if (value.contains("command")) {
      side.kind = SuiteSide::Kind::command;
      side.command = r.string(value["command"], where + ".command");
      if (side.command.find("{out}") == std::string::npos) {
        r.fail(where + ".command", "must name {out}, the PNG it writes");
      }
    }
    if (value.contains("rules")) side.rules = r.string(value["rules"], where + ".rules");
    if (value.contains("context")) side.context = r.string(value["context"], where + ".context");
    if (value.contains("name")) side.name = r.string(value["name"], where + ".name");
    if (side.kind == SuiteSide::Kind::golden && (!side.rules.empty() || !side.context.empty())) {
      r.fail(where, "a golden has no rules or context");
    }
  }
  if (side.kind == SuiteSide::Kind::pipeline) {
    try {
      find_pipeline(side.pipeline);
      if (!side.context.empty()) check_renderer_options({side.context});
    } catch (const InputError& e) {
      r.fail(where, e.what());
    }
  }
  if (side.name.empty()) {
    side.name = side.kind == SuiteSide::Kind::pipeline ? side.pipeline
                : side.kind == SuiteSide::Kind::golden ? "golden"
                                                       : "command";
  }
  return side;
}

std::vector<SuiteSide> parse_sides(const Reader& r, const json& value, const std::string& where,
                                   const std::string& folder) {
  if (!value.is_array()) return {parse_side(r, value, where, folder)};
  if (value.empty()) r.fail(where, "must not be empty");
  std::vector<SuiteSide> sides;
  for (std::size_t i = 0; i < value.size(); ++i) {
    sides.push_back(parse_side(r, value[i], where + "[" + std::to_string(i) + "]", folder));
  }
  return sides;
}

void check_shading(const Reader& r, const std::string& shading, const std::string& where) {
  Shading named;
  if (!shading_named(shading, named)) r.fail(where, unknown_shading(shading));
}

void check_size(const Reader& r, const std::string& size, const std::string& where) {
  ImageSize parsed;
  if (const std::string problem = image_size_problem(size, parsed); !problem.empty())
    r.fail(where, problem);
}

// What a group (and a case within it) sets for its cases.
struct Settings {
  json policy, warn;
  double timeout = 300.0;
};

Settings settings_in(const Reader& r, const json& object, const std::string& where,
                     Settings settings) {
  if (object.contains("policy")) settings.policy = merged(settings.policy, object["policy"]);
  if (object.contains("warn_policy")) settings.warn = merged(settings.warn, object["warn_policy"]);
  if (object.contains("timeout")) {
    settings.timeout = r.number(object["timeout"], where + ".timeout", 0.1, 86400.0);
  }
  return settings;
}

void apply_settings(const Reader& r, const Settings& s, const std::string& where, SuiteCase& c) {
  c.policy = parse_policy(r, s.policy.is_null() ? json::object() : s.policy, where + ".policy");
  if (!s.warn.is_null()) c.warn = parse_policy(r, s.warn, where + ".warn_policy");
  c.timeout = s.timeout;
}

std::string resolve_scene(const std::string& folder, const std::string& scene) {
  return is_builtin(scene) ? scene : from_folder(folder, scene);
}

// The golden path may name its case: goldens/{case}.png.
void name_golden(SuiteSide& side, const std::string& case_name) {
  const auto at = side.golden.find("{case}");
  if (at != std::string::npos) side.golden.replace(at, 6, case_name);
}

// Refuses a group that would take the manifest past `max_cases`, before any of its cases is
// made. `adding` is SIZE_MAX where counting it overflowed.
void check_case_count(const Reader& r, const std::string& where, std::size_t before,
                      std::size_t adding, std::size_t max_cases) {
  if (adding <= max_cases && before <= max_cases - adding) return;
  const std::string count =
      adding == SIZE_MAX ? "over " + std::to_string(SIZE_MAX) : std::to_string(adding);
  r.fail(where,
         "expands to " + count + " cases, " +
             (before ? "which with the " + std::to_string(before) + " before it pass " : "past ") +
             "the " + std::to_string(max_cases) +
             " a manifest may hold; split the suite into several manifests");
}

void add_cross_product(const Reader& r, const json& g, const std::string& where,
                       const std::string& group, const std::string& folder, const Settings& s,
                       std::size_t max_cases, std::vector<SuiteCase>& cases) {
  if (!g.contains("scenes") || !g.contains("a") || !g.contains("b")) {
    r.fail(where, "a group needs scenes, a and b (or cases, or random)");
  }
  const std::vector<std::string> scenes = r.strings(g["scenes"], where + ".scenes");
  const std::vector<SuiteSide> as = parse_sides(r, g["a"], where + ".a", folder);
  const std::vector<SuiteSide> bs = parse_sides(r, g["b"], where + ".b", folder);
  // A dimension the group does not give has one value, the default, and no part in the names.
  auto dimension = [&](const char* key, std::string fallback) {
    return g.contains(key) ? r.strings(g[key], where + "." + key)
                           : std::vector<std::string>{std::move(fallback)};
  };
  const std::vector<std::string> rules = dimension("rules", "notes");
  const std::vector<std::string> shadings = dimension("shading", "");
  const std::vector<std::string> sizes = dimension("sizes", "");
  const std::vector<std::string> contexts = dimension("contexts", "egl");
  for (const std::string& shading : shadings) {
    if (!shading.empty()) check_shading(r, shading, where + ".shading");
  }
  for (const std::string& size : sizes) {
    if (!size.empty()) check_size(r, size, where + ".sizes");
  }
  for (const std::string& context : contexts) {
    try {
      check_renderer_options({context});
    } catch (const InputError& e) {
      r.fail(where + ".contexts", e.what());
    }
  }
  const bool wireframe = g.contains("wireframe") && r.boolean(g["wireframe"], where + ".wireframe");
  std::size_t product = 1;
  for (std::size_t n : {scenes.size(), as.size(), bs.size(), rules.size(), shadings.size(),
                        sizes.size(), contexts.size()}) {
    if (__builtin_mul_overflow(product, n, &product)) product = SIZE_MAX;
  }
  check_case_count(r, where, cases.size(), product, max_cases);

  for (const std::string& scene : scenes) {
    for (const SuiteSide& a : as) {
      for (const SuiteSide& b : bs) {
        for (const std::string& rule : rules) {
          for (const std::string& shading : shadings) {
            for (const std::string& size : sizes) {
              for (const std::string& context : contexts) {
                SuiteCase c;
                c.group = group;
                c.scene = resolve_scene(folder, scene);
                c.a = a;
                c.b = b;
                c.rules = rule;
                c.shading = shading;
                c.size = size;
                c.context = context;
                c.wireframe = wireframe;
                std::string name =
                    scene_part(scene) + "." + name_part(a.name) + "." + name_part(b.name);
                if (g.contains("rules")) name += "." + name_part(rule);
                if (g.contains("shading")) name += "." + shading;
                if (g.contains("sizes")) name += "." + size;
                if (g.contains("contexts")) name += "." + context;
                if (wireframe) name += ".wireframe";
                c.name = group + "." + name;
                name_golden(c.a, name);
                name_golden(c.b, name);
                apply_settings(r, s, where, c);
                cases.push_back(std::move(c));
              }
            }
          }
        }
      }
    }
  }
}

void add_single_cases(const Reader& r, const json& list, const std::string& where,
                      const std::string& group, const std::string& folder, const Settings& s,
                      std::size_t max_cases, std::vector<SuiteCase>& cases) {
  if (!list.is_array() || list.empty()) r.fail(where, "must be a non-empty array");
  check_case_count(r, where, cases.size(), list.size(), max_cases);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const json& e = list[i];
    r.only_keys(e, at,
                {"name", "scene", "a", "b", "rules", "shading", "size", "context", "wireframe",
                 "policy", "warn_policy", "timeout"});
    if (!e.contains("name") || !e.contains("scene") || !e.contains("a") || !e.contains("b")) {
      r.fail(at, "a case needs name, scene, a and b");
    }
    SuiteCase c;
    c.group = group;
    const std::string name = name_part(r.string(e["name"], at + ".name"));
    c.name = group + "." + name;
    c.scene = resolve_scene(folder, r.string(e["scene"], at + ".scene"));
    c.a = parse_side(r, e["a"], at + ".a", folder);
    c.b = parse_side(r, e["b"], at + ".b", folder);
    name_golden(c.a, name);
    name_golden(c.b, name);
    if (e.contains("rules")) c.rules = r.string(e["rules"], at + ".rules");
    if (e.contains("shading")) {
      c.shading = r.string(e["shading"], at + ".shading");
      check_shading(r, c.shading, at + ".shading");
    }
    if (e.contains("size")) {
      c.size = r.string(e["size"], at + ".size");
      check_size(r, c.size, at + ".size");
    }
    if (e.contains("context")) c.context = r.string(e["context"], at + ".context");
    if (e.contains("wireframe")) c.wireframe = r.boolean(e["wireframe"], at + ".wireframe");
    apply_settings(r, settings_in(r, e, at, s), at, c);
    cases.push_back(std::move(c));
  }
}

void add_random_cases(const Reader& r, const json& g, const std::string& where,
                      const std::string& group, const std::string& generated_folder,
                      const Settings& s, std::size_t max_cases, std::vector<SuiteCase>& cases) {
  const int count = r.integer(g["random"], where + ".random", 1, 1000000);
  check_case_count(r, where, cases.size(), std::size_t(count), max_cases);
  if (!g.contains("models")) r.fail(where, "a random group needs models (a set such as \"all\")");
  const std::vector<std::string> names = r.strings(g["models"], where + ".models");
  const std::uint64_t seed =
      g.contains("seed") ? std::uint64_t(r.number(g["seed"], where + ".seed", 0, 9.007e15)) : 1;
  std::vector<std::string> left_out;
  std::vector<SweepModel> models;
  std::filesystem::create_directories(generated_folder);
  try {
    models = resolve_sweep_models(names, generated_folder, left_out);
  } catch (const InputError& e) {
    r.fail(where + ".models", e.what());
  }
  if (models.empty()) r.fail(where + ".models", "no model of these loads");
  // Case i views model i mod M, as in the sweep; listed model by model, so that a worker keeps
  // one model loaded from case to case.
  const int model_count = int(models.size());
  for (int m = 0; m < model_count && m < count; ++m) {
    for (int i = m; i < count; i += model_count) {
      const SweepModel& model = models[std::size_t(m)];
      SuiteCase c;
      c.group = group;
      c.name = group + "." + std::to_string(i) + "." + name_part(model.name);
      c.scene = model.spec;
      c.a.pipeline = c.a.name = "cpu-raster";
      c.b.pipeline = c.b.name = "gl";  // the generator picks gl-shader or gl-fixed per case
      RandomView view;
      view.model = model.spec;
      view.seed = seed;
      view.index = i;
      view.max_lights = model.max_lights;
      if (model.frame) {
        view.frame =
            std::array<float, 6>{model.frame->min.x, model.frame->min.y, model.frame->min.z,
                                 model.frame->max.x, model.frame->max.y, model.frame->max.z};
      }
      c.random = view;
      apply_settings(r, s, where, c);
      cases.push_back(std::move(c));
    }
  }
}

}  // namespace

Manifest load_manifest(const std::string& path, const std::string& generated_folder) {
  return parse_manifest(read_input_file(path, "a manifest"), path, generated_folder);
}

Manifest parse_manifest(std::string_view text, const std::string& path,
                        const std::string& generated_folder, std::size_t max_cases) {
  Manifest manifest;
  manifest.path = path;
  manifest.folder = std::filesystem::path(path).parent_path().string();
  if (manifest.folder.empty()) manifest.folder = ".";
  const Reader r(path);
  const json root = parse_json(text, path);
  r.only_keys(root, "manifest",
              {"description", "policy", "warn_policy", "timeout", "gl_version", "groups"});
  if (root.contains("description")) {
    manifest.description = r.string(root["description"], "description");
  }
  if (root.contains("gl_version")) manifest.gl_version = r.string(root["gl_version"], "gl_version");
  const Settings top = settings_in(r, root, "manifest", Settings{json::object(), nullptr, 300.0});
  if (!root.contains("groups") || !root["groups"].is_array() || root["groups"].empty()) {
    r.fail("groups", "a manifest needs a non-empty array of groups");
  }
  std::set<std::string> group_names;
  const json& groups = root["groups"];
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string where = "groups[" + std::to_string(i) + "]";
    const json& g = groups[i];
    r.only_keys(
        g, where,
        {"name", "description", "scenes", "a", "b", "rules", "shading", "sizes", "contexts",
         "wireframe", "policy", "warn_policy", "timeout", "cases", "random", "seed", "models"});
    if (!g.contains("name")) r.fail(where, "a group needs a name");
    const std::string group = name_part(r.string(g["name"], where + ".name"));
    if (!group_names.insert(group).second) r.fail(where + ".name", "'" + group + "' twice");
    const Settings s = settings_in(r, g, where, top);
    if (g.contains("cases")) {
      add_single_cases(r, g["cases"], where + ".cases", group, manifest.folder, s, max_cases,
                       manifest.cases);
    } else if (g.contains("random")) {
      add_random_cases(r, g, where, group, generated_folder, s, max_cases, manifest.cases);
    } else {
      add_cross_product(r, g, where, group, manifest.folder, s, max_cases, manifest.cases);
    }
  }
  std::set<std::string> names;
  for (SuiteCase& c : manifest.cases) {
    c.gl_version = manifest.gl_version;
    if (!names.insert(c.name).second) {
      r.fail("groups", "two cases are named '" + c.name + "': give their sides a \"name\"");
    }
  }
  return manifest;
}

bool matches_filter(const std::string& name, const std::string& glob) {
  return fnmatch(glob.c_str(), name.c_str(), 0) == 0;
}

std::vector<std::size_t> shard_cases(std::size_t count, const std::string& shard) {
  const auto slash = shard.find('/');
  std::size_t k = 0, n = 0;
  const char* end = shard.data() + shard.size();
  const bool ok =
      slash != std::string::npos &&
      std::from_chars(shard.data(), shard.data() + slash, k).ptr == shard.data() + slash &&
      std::from_chars(shard.data() + slash + 1, end, n).ptr == end && n >= 1 && k >= 1 && k <= n;
  if (!ok) throw InputError("--shard: '" + shard + "' is not K/N with 1 <= K <= N, e.g. 2/4");
  std::vector<std::size_t> chosen;
  for (std::size_t i = k - 1; i < count; i += n) chosen.push_back(i);
  return chosen;
}

// --- the cases as JSON, for the worker processes ---

namespace {

json policy_json(const SuitePolicy& p) {
  json j = {{"kind", int(p.compare.kind)},
            {"tolerance", p.compare.tolerance},
            {"max_fraction", p.compare.max_fraction},
            {"hard_fail", p.compare.hard_fail},
            {"radius", p.compare.radius},
            {"include_alpha", p.compare.include_alpha}};
  if (p.max_coverage) j["max_coverage"] = *p.max_coverage;
  if (p.max_visibility) j["max_visibility"] = *p.max_visibility;
  return j;
}

SuitePolicy policy_from(const json& j) {
  SuitePolicy p;
  p.compare.kind = PolicyKind(j.at("kind").get<int>());
  p.compare.tolerance = j.at("tolerance");
  p.compare.max_fraction = j.at("max_fraction");
  p.compare.hard_fail = j.at("hard_fail");
  p.compare.radius = j.at("radius");
  p.compare.include_alpha = j.at("include_alpha");
  if (j.contains("max_coverage")) p.max_coverage = j["max_coverage"].get<std::size_t>();
  if (j.contains("max_visibility")) p.max_visibility = j["max_visibility"].get<std::size_t>();
  return p;
}

json side_json(const SuiteSide& s) {
  return {{"kind", int(s.kind)},  {"pipeline", s.pipeline}, {"rules", s.rules},
          {"context", s.context}, {"golden", s.golden},     {"command", s.command},
          {"name", s.name}};
}

SuiteSide side_from(const json& j) {
  SuiteSide s;
  s.kind = SuiteSide::Kind(j.at("kind").get<int>());
  s.pipeline = j.at("pipeline");
  s.rules = j.at("rules");
  s.context = j.at("context");
  s.golden = j.at("golden");
  s.command = j.at("command");
  s.name = j.at("name");
  return s;
}

json case_definition(const SuiteCase& c) {
  json j = {{"name", c.name},
            {"group", c.group},
            {"scene", c.scene},
            {"a", side_json(c.a)},
            {"b", side_json(c.b)},
            {"rules", c.rules},
            {"shading", c.shading},
            {"size", c.size},
            {"context", c.context},
            {"wireframe", c.wireframe},
            {"gl_version", c.gl_version}};
  if (c.random) {
    j["random"] = {{"model", c.random->model},
                   {"seed", c.random->seed},
                   {"index", c.random->index},
                   {"max_lights", c.random->max_lights}};
    if (c.random->frame) j["random"]["frame"] = *c.random->frame;
  }
  return j;
}

json case_policies(const SuiteCase& c) {
  json j = {{"policy", policy_json(c.policy)}};
  if (c.warn) j["warn"] = policy_json(*c.warn);
  return j;
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char byte : text) hash = (hash ^ byte) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace

CaseDigests digest_cases(const std::vector<SuiteCase>& cases,
                         const std::vector<std::size_t>& chosen,
                         const std::vector<std::string>& local_folders) {
  json definitions = json::array(), policies = json::array();
  for (std::size_t i : chosen) {
    definitions.push_back(case_definition(cases[i]));
    policies.push_back(case_policies(cases[i]));
  }
  std::string text = definitions.dump(-1, ' ', false, json::error_handler_t::replace);
  for (std::size_t f = 0; f < local_folders.size(); ++f) {
    // As from_folder writes the paths in it; "." puts no prefix on them.
    std::string folder = std::filesystem::path(local_folders[f]).lexically_normal().string();
    while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
    if (folder.empty() || folder == ".") continue;
    folder += "/";
    const std::string stand_in = "<folder " + std::to_string(f) + ">/";
    for (auto at = text.find(folder); at != text.npos;
         at = text.find(folder, at + stand_in.size())) {
      text.replace(at, folder.size(), stand_in);
    }
  }
  return {fnv1a_hex(text), fnv1a_hex(policies.dump())};
}

std::string cases_json(const std::vector<SuiteCase>& cases) {
  json list = json::array();
  for (const SuiteCase& c : cases) {
    json j = case_definition(c);
    j.update(case_policies(c));
    j["timeout"] = c.timeout;
    list.push_back(std::move(j));
  }
  return list.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::vector<SuiteCase> parse_cases_json(const std::string& text) {
  std::vector<SuiteCase> cases;
  for (const json& j : parse_json(text, "the cases file")) {
    SuiteCase c;
    c.name = j.at("name");
    c.group = j.at("group");
    c.scene = j.at("scene");
    c.a = side_from(j.at("a"));
    c.b = side_from(j.at("b"));
    c.rules = j.at("rules");
    c.shading = j.at("shading");
    c.size = j.at("size");
    c.context = j.at("context");
    c.wireframe = j.at("wireframe");
    c.policy = policy_from(j.at("policy"));
    c.timeout = j.at("timeout");
    c.gl_version = j.at("gl_version");
    if (j.contains("warn")) c.warn = policy_from(j["warn"]);
    if (j.contains("random")) {
      const json& v = j["random"];
      RandomView view;
      view.model = v.at("model");
      view.seed = v.at("seed");
      view.index = v.at("index");
      view.max_lights = v.at("max_lights");
      if (v.contains("frame")) view.frame = v["frame"].get<std::array<float, 6>>();
      c.random = view;
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace pipediff
