// PipelineRules: every point where the notes' pipeline and OpenGL's differ, each a named choice
// (docs/pipelines.md). Two presets, `notes` and `gl`. Each rule has an id (RuleId) and
// a descriptor: the member of PipelineRules it sets, its value labels (the ones the command line,
// scene files and reports use), its notes and gl values, the stage of the pipeline it acts in and
// the section of the notes it comes from. docs/adding-a-rule.md says what a new rule needs.
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pipediff {

enum class Coverage : std::uint8_t { rakes, pixel_centre };
enum class Interpolation : std::uint8_t { affine, perspective };
enum class NearPlane : std::uint8_t { cull, clip };
enum class DepthRule : std::uint8_t { inverse_z, window_z24 };
enum class Faces : std::uint8_t { all, cull_back };
enum class Specular : std::uint8_t { reflected_ray, half_vector };
enum class Falloff : std::uint8_t { inverse_square, gl_attenuation };
enum class Ambient : std::uint8_t { floor, add };
enum class ColourOut : std::uint8_t { clamp_truncate, clamp_round_even };
enum class TextureFilter : std::uint8_t { notes_nearest, gl_nearest, gl_bilinear };
enum class Lines : std::uint8_t { dda, gl };
enum class FlatPoint : std::uint8_t { centroid, provoking_vertex };
enum class Transform : std::uint8_t { notes, matrix };
enum class Intersect : std::uint8_t { notes, moller_trumbore };

// The rules in the order of docs/pipelines.md's table, which is the order of every list of them.
enum class RuleId : std::uint8_t {
  coverage,
  interpolation,
  near_plane,
  depth,
  faces,
  specular,
  falloff,
  ambient,
  colour_out,
  texture,
  lines,
  flat,
  transform,
  intersect,
};
inline constexpr std::size_t rule_count = 14;
inline constexpr std::size_t max_rule_values = 3;

// Each value type names its rule, so that a value alone says which rule it belongs to:
// RuleSupport::only(Coverage::pixel_centre).
constexpr RuleId rule_of(Coverage) { return RuleId::coverage; }
constexpr RuleId rule_of(Interpolation) { return RuleId::interpolation; }
constexpr RuleId rule_of(NearPlane) { return RuleId::near_plane; }
constexpr RuleId rule_of(DepthRule) { return RuleId::depth; }
constexpr RuleId rule_of(Faces) { return RuleId::faces; }
constexpr RuleId rule_of(Specular) { return RuleId::specular; }
constexpr RuleId rule_of(Falloff) { return RuleId::falloff; }
constexpr RuleId rule_of(Ambient) { return RuleId::ambient; }
constexpr RuleId rule_of(ColourOut) { return RuleId::colour_out; }
constexpr RuleId rule_of(TextureFilter) { return RuleId::texture; }
constexpr RuleId rule_of(Lines) { return RuleId::lines; }
constexpr RuleId rule_of(FlatPoint) { return RuleId::flat; }
constexpr RuleId rule_of(Transform) { return RuleId::transform; }
constexpr RuleId rule_of(Intersect) { return RuleId::intersect; }

struct PipelineRules {
  Coverage coverage = Coverage::rakes;
  Interpolation interpolation = Interpolation::affine;
  NearPlane near_plane = NearPlane::cull;
  DepthRule depth = DepthRule::inverse_z;
  Faces faces = Faces::all;
  Specular specular = Specular::reflected_ray;
  Falloff falloff = Falloff::inverse_square;
  Ambient ambient = Ambient::floor;
  ColourOut colour_out = ColourOut::clamp_truncate;
  TextureFilter texture = TextureFilter::notes_nearest;
  Lines lines = Lines::dda;
  FlatPoint flat = FlatPoint::centroid;
  Transform transform = Transform::notes;
  Intersect intersect = Intersect::notes;

  friend bool operator==(const PipelineRules&, const PipelineRules&) = default;
};

// Where in the pipeline a rule acts.
enum class RuleStage : std::uint8_t { vertex, raster, shading, output, ray };
std::string_view stage_name(RuleStage stage);

// One rule: what the command line, reports and capability checks know of it. A value is its
// enum's underlying number, which indexes `labels`.
struct RuleDescriptor {
  RuleId id;
  std::string_view name;  // "near": the command line's name
  std::array<std::string_view, max_rule_values> labels;
  int value_count;
  int notes_value;
  int gl_value;
  RuleStage stage;
  std::string_view notes_section;  // where the notes' value comes from: "3.3"
  std::string_view meaning;        // one line for --help and reports
  int (*get)(const PipelineRules&);
  void (*set)(PipelineRules&, int value);

  std::span<const std::string_view> values() const {
    return {labels.data(), std::size_t(value_count)};
  }
  std::string setting(int value) const;  // "near=clip"
};

// Every rule, indexed by RuleId.
const std::array<RuleDescriptor, rule_count>& rule_descriptors();
const RuleDescriptor& describe(RuleId id);

inline int rule_value(const PipelineRules& rules, RuleId id) { return describe(id).get(rules); }
inline void set_rule_value(PipelineRules& rules, RuleId id, int value) {
  describe(id).set(rules, value);
}

PipelineRules notes_rules();
PipelineRules gl_rules();

// A set of rules, by id.
using RuleSet = std::bitset<rule_count>;
inline std::size_t bit(RuleId id) { return std::size_t(id); }

// What a `--rules` specification asks for: `notes`, `gl`, or `RULE=VALUE,...` (optionally after a
// preset: `gl,faces=cull-back`). The preset gives every rule not named.
struct RuleSpec {
  PipelineRules rules;
  RuleSet named;  // the rules given by name, which a renderer must follow or refuse
};

// Throws InputError naming the part that is not a preset, a rule or one of its values (with the
// valid ones listed).
// `where` names what the spec came from in messages: "--rules", "set a.coverage=rakes".
RuleSpec parse_rules(std::string_view spec, std::string_view where = "--rules");

// "coverage=rakes,interpolation=affine,..." in table order.
std::string describe_rules(const PipelineRules& rules);

// Each rule's {name, value}, in the rule table's order.
std::vector<std::pair<std::string, std::string>> rule_settings(const PipelineRules& rules);

// The shortest --rules specification for `rules`: the nearer preset, then each rule that
// differs from it ("gl,coverage=rakes"); parse_rules gives `rules` back.
std::string rule_spec(const PipelineRules& rules);

// What a comparison of two sides is called, by the rules they were asked for (`--rules` texts),
// the same in diff, explain, lesson and the window: "the notes against GL" (A on the notes'
// rules, B on GL's: explain's start), "both on the notes' rules" (diff's default: B as far as it
// can follow them), "both on GL's rules", else "A on R1, B on R2".
std::string comparison_name(const std::string& a_rules, const std::string& b_rules);
inline constexpr const char* notes_against_gl = "the notes against GL";

}  // namespace pipediff
