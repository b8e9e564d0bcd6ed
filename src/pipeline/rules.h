// PipelineRules: every point where the notes' pipeline and OpenGL's differ, each a named choice
// (DESIGN.md, "Pipeline rules"). Two presets, `notes` and `gl`. The labels here are the ones the
// command line, scene files and reports use.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace pipediff {

enum class Coverage { rakes, pixel_centre };
enum class Interpolation { affine, perspective };
enum class NearPlane { cull, clip };
enum class DepthRule { inverse_z, window_z24 };
enum class Faces { all, cull_back };
enum class Specular { reflected_ray, half_vector };
enum class Falloff { inverse_square, gl_attenuation };
enum class Ambient { floor, add };
enum class ColourOut { clamp_truncate, clamp_round_even };
enum class TextureFilter { notes_nearest, gl_nearest, gl_bilinear };
enum class Lines { dda, gl };
enum class FlatPoint { centroid, provoking_vertex };
enum class Transform { notes, matrix };
enum class Intersect { notes, moller_trumbore };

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

PipelineRules notes_rules();
PipelineRules gl_rules();

// One rule as the command line sees it: its name, its value labels (index = enum value) and the
// value each preset gives it.
struct RuleInfo {
  std::string_view name;
  std::vector<std::string_view> values;
  int notes_value;
  int gl_value;
  std::string_view meaning;  // one line for --help and reports
};
const std::vector<RuleInfo>& rule_table();

// Reads and writes a rule by its index in rule_table().
int rule_value(const PipelineRules& rules, std::size_t rule);
void set_rule_value(PipelineRules& rules, std::size_t rule, int value);

// What a renderer can follow: supports(rule, value) for each entry of rule_table().
using RuleSupport = std::function<bool(std::size_t rule, int value)>;

struct RuleRequest {
  PipelineRules rules;            // what the renderer will actually do
  std::vector<std::string> kept;  // "coverage=rakes (cpu-raster cannot do pixel-centre)"
};

// Parses `notes`, `gl`, or `RULE=VALUE,...` (optionally after a preset: `gl,faces=cull-back`).
// A preset is applied as far as `support` allows; every rule held at another value is listed
// in `kept`. A rule named explicitly with a value the renderer cannot follow is refused with an
// InputError naming it. Unknown names and values are refused with the valid ones listed.
RuleRequest resolve_rules(std::string_view spec, const RuleSupport& support,
                          std::string_view renderer_name);

// "coverage=rakes,interpolation=affine,..." in table order.
std::string describe_rules(const PipelineRules& rules);

}  // namespace pipediff
