// A suite manifest: groups of cases, each case one comparison of side A with side B under a
// policy. A group is a cross product (scenes x a x b x rules x shading x sizes x contexts), a
// list of single cases, or random views from the conformance sweep's generator. docs/suite.md
// documents every key; load_manifest expands the groups into the cases the runner draws.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compare/compare.h"

namespace pipediff {

// One side of a case: a pipeline, a stored image, or an outside renderer run as a command.
struct SuiteSide {
  enum class Kind { pipeline, golden, command };
  Kind kind = Kind::pipeline;
  std::string pipeline;  // pipeline: cpu-raster, cpu-ray, gl-shader, gl-fixed
  std::string rules;     // pipeline and command: empty for the case's rules
  std::string context;   // pipeline: empty for the case's context
  std::string golden;    // golden: the PNG's path, from the manifest's folder
  std::string command;   // command: the shell command, placeholders still in it
  std::string name;      // how reports name the side
};

// The comparison's policy as `compare` takes it, with limits on the causes on top.
struct SuitePolicy {
  ComparePolicy compare;
  std::optional<std::size_t> max_coverage, max_visibility;  // unset: no limit
};

// A random view of one model, drawn as the conformance sweep draws it (sweep/random_view.h):
// cpu-raster against the GL pipeline the generator picks, under its rules.
struct RandomView {
  std::string model;  // the model's spec, as load_scene takes it
  std::uint64_t seed = 0;
  int index = 0;
  int max_lights = 2;
  std::optional<std::array<float, 6>> frame;  // min and max of what every view keeps in view
};

struct SuiteCase {
  std::string name;  // "group.case": unique, what --filter and baselines match
  std::string group;
  std::string scene;  // a built-in name, or a scene or OBJ path from the manifest's folder
  SuiteSide a, b;
  std::string rules = "notes";  // as --rules takes them
  std::string shading;          // empty: the scene's own
  std::string size;             // WxH; empty: the scene's own
  std::string context = "egl";
  bool wireframe = false;
  SuitePolicy policy;
  std::optional<SuitePolicy> warn;  // within it, a case beyond `policy` is a QualityWarning
  double timeout = 300.0;           // seconds, reruns each get their own
  std::optional<RandomView> random;
  std::string gl_version;  // the manifest's: a GL side drawn on another version fails
};

struct Manifest {
  std::string path;    // as given
  std::string folder;  // the folder its relative paths start from
  std::string description;
  std::string gl_version;  // when set: a case drawn on another GL version fails, naming both
  std::vector<SuiteCase> cases;
};

// Throws InputError naming the file and the key (groups[2].b: ...) on anything it cannot use:
// unknown keys, wrong types, unknown pipelines or policies, duplicate case names. Generated
// models of random groups are written into `generated_folder`.
Manifest load_manifest(const std::string& path, const std::string& generated_folder);
// The most cases a manifest may expand to: a cross product of short lists grows past any
// machine's memory long before its text is long. A group that would pass it is refused before
// any of its cases is made.
constexpr std::size_t max_manifest_cases = 1000000;
// load_manifest on the manifest's text; `path` names it in messages and its folder is where
// relative paths start. At most `max_cases` cases.
Manifest parse_manifest(std::string_view text, const std::string& path,
                        const std::string& generated_folder,
                        std::size_t max_cases = max_manifest_cases);

// Whether `name` matches the glob (`*` any run of characters, `?` one, as fnmatch).
bool matches_filter(const std::string& name, const std::string& glob);

// The cases of shard k of n (1-based): every n-th case from the k-th, so shards stay stable as
// long as the manifest does. Throws InputError for a malformed K/N.
std::vector<std::size_t> shard_cases(std::size_t count, const std::string& shard);

// Digests of the cases chosen[i] (FNV-1a, 64 bits, hex): of their definitions without their
// policies, and of their policies (RunIdentity). Paths inside `local_folders` (the manifest's
// folder, the folder of generated models) count from there, so that shards drawn on machines
// with other checkouts, or into other --out folders, have the same digests.
struct CaseDigests {
  std::string cases, policies;
};
CaseDigests digest_cases(const std::vector<SuiteCase>& cases,
                         const std::vector<std::size_t>& chosen,
                         const std::vector<std::string>& local_folders);

// The cases as JSON and back, for worker processes: the runner expands the manifest once.
std::string cases_json(const std::vector<SuiteCase>& cases);
std::vector<SuiteCase> parse_cases_json(const std::string& text);

}  // namespace pipediff
