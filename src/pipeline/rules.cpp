// The rule descriptors and the parsing of --rules specifications.
#include "pipeline/rules.h"

#include <type_traits>

#include "base/error.h"

namespace pipediff {
namespace {

// A descriptor for the rule that member `Field` holds: its accessors come from the member, and
// its values must be of the member's type and belong to rule `Id`, so the table cannot pair a
// rule with another rule's member or values.
template <RuleId Id, auto Field, class Enum>
constexpr RuleDescriptor rule(std::string_view name,
                              std::array<std::string_view, max_rule_values> labels, Enum notes,
                              Enum gl, RuleStage stage, std::string_view notes_section,
                              std::string_view meaning) {
  using Member = std::remove_cvref_t<decltype(std::declval<PipelineRules&>().*Field)>;
  static_assert(std::is_same_v<Member, Enum>, "the values are not of the member's type");
  static_assert(rule_of(Enum{}) == Id, "the member belongs to another rule");
  int count = 0;
  while (count < int(max_rule_values) && !labels[count].empty()) ++count;
  return {Id,
          name,
          labels,
          count,
          int(notes),
          int(gl),
          stage,
          notes_section,
          meaning,
          [](const PipelineRules& r) { return int(r.*Field); },
          [](PipelineRules& r, int value) { r.*Field = Enum(value); }};
}

using R = PipelineRules;
using S = RuleStage;

// clang-format off
constexpr std::array<RuleDescriptor, rule_count> descriptors = {
    rule<RuleId::coverage, &R::coverage>("coverage", {"rakes", "pixel-centre"},
        Coverage::rakes, Coverage::pixel_centre, S::raster, "3.3",
        "which pixels a triangle fills: the notes' rakes (3.3) or GL's pixel-centre sampling"),
    rule<RuleId::interpolation, &R::interpolation>("interpolation", {"affine", "perspective"},
        Interpolation::affine, Interpolation::perspective, S::raster, "3.3.1",
        "attributes across a triangle: affine in screen space (3.3.1) or perspective-correct"),
    rule<RuleId::near_plane, &R::near_plane>("near", {"cull", "clip"},
        NearPlane::cull, NearPlane::clip, S::vertex, "3.5",
        "a triangle with a vertex behind the camera: culled (3.5) or clipped"),
    rule<RuleId::depth, &R::depth>("depth", {"inverse-z", "window-z24"},
        DepthRule::inverse_z, DepthRule::window_z24, S::output, "3.4.1",
        "the depth test: 1/|z| as float, larger wins (3.4.1), or 24-bit window z"),
    rule<RuleId::faces, &R::faces>("faces", {"all", "cull-back"},
        Faces::all, Faces::all, S::raster, "3.5",
        "back-face culling: off or on, the same choice on every side"),
    rule<RuleId::specular, &R::specular>("specular", {"reflected", "half-vector"},
        Specular::reflected_ray, Specular::half_vector, S::shading, "5.3",
        "specular term: reflected ray (R.V)^n (5.3) or half vector (N.H)^n gated by N.L > 0"),
    rule<RuleId::falloff, &R::falloff>("falloff", {"inverse-square", "gl"},
        Falloff::inverse_square, Falloff::gl_attenuation, S::shading, "5.1",
        "light falloff: S / (4 pi d^2) (5.1) or 1 / (kc + kl d + kq d^2)"),
    rule<RuleId::ambient, &R::ambient>("ambient", {"floor", "add"},
        Ambient::floor, Ambient::add, S::shading, "5.4",
        "ambient light (5.4): a floor max(I, a) or an added term"),
    rule<RuleId::colour_out, &R::colour_out>("colour", {"clamp-truncate", "round-even"},
        ColourOut::clamp_truncate, ColourOut::clamp_round_even, S::output, "5",
        "float to 8 bits: clamp per pixel and truncate, or clamp per vertex and round to even"),
    rule<RuleId::texture, &R::texture>("texture", {"nearest", "gl-nearest", "gl-bilinear"},
        TextureFilter::notes_nearest, TextureFilter::gl_nearest, S::shading, "3.3.1",
        "texture lookup: nearest by floor(uv * size), or GL texel centres (nearest, bilinear)"),
    rule<RuleId::lines, &R::lines>("lines", {"dda", "gl"},
        Lines::dda, Lines::gl, S::raster, "3.2",
        "lines and points: the DDA of 3.2 with max(2, |dx|, |dy|) steps and the pixels nearest a "
        "point, or GL's rasterisation (points with their centre outside the view dropped)"),
    rule<RuleId::flat, &R::flat>("flat", {"centroid", "provoking-vertex"},
        FlatPoint::centroid, FlatPoint::provoking_vertex, S::shading, "5.5",
        "flat shading lights a face once: at its centroid, or at its last vertex as GL_FLAT"),
    rule<RuleId::transform, &R::transform>("transform", {"notes", "matrix"},
        Transform::notes, Transform::matrix, S::vertex, "2.3, 3.4",
        "vertex to pixel: camera space (2.3) then 3.4's formula, or GL's one 4x4 matrix, 1/w, viewport"),
    rule<RuleId::intersect, &R::intersect>("intersect", {"notes", "moller-trumbore"},
        Intersect::notes, Intersect::moller_trumbore, S::ray, "4",
        "cpu-ray's ray/triangle test: the notes' matrix solve (4) or Moller-Trumbore; rasterisers ignore it"),
};
// clang-format on

constexpr bool indexed_by_id() {
  for (std::size_t i = 0; i < descriptors.size(); ++i) {
    if (std::size_t(descriptors[i].id) != i) return false;
  }
  return true;
}
static_assert(indexed_by_id(), "descriptors must be listed in RuleId order");

std::string join(std::span<const std::string_view> items) {
  std::string out;
  for (auto item : items) out += (out.empty() ? "" : ", ") + std::string(item);
  return out;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  while (!text.empty()) {
    const auto end = text.find(separator);
    parts.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return parts;
}

PipelineRules preset(bool gl) {
  PipelineRules rules;
  for (const RuleDescriptor& rule : descriptors)
    rule.set(rules, gl ? rule.gl_value : rule.notes_value);
  return rules;
}

}  // namespace

std::string_view stage_name(RuleStage stage) {
  switch (stage) {
    case RuleStage::vertex: return "vertex";
    case RuleStage::raster: return "raster";
    case RuleStage::shading: return "shading";
    case RuleStage::output: return "output";
    case RuleStage::ray: return "ray";
  }
  return "?";
}

std::string RuleDescriptor::setting(int value) const {
  return std::string(name) + "=" + std::string(labels[value]);
}

const std::array<RuleDescriptor, rule_count>& rule_descriptors() { return descriptors; }
const RuleDescriptor& describe(RuleId id) { return descriptors[std::size_t(id)]; }

PipelineRules notes_rules() { return preset(false); }
PipelineRules gl_rules() { return preset(true); }

RuleSpec parse_rules(std::string_view spec, std::string_view where) {
  const std::string at = std::string(where) + ": ";
  RuleSpec out{notes_rules(), {}};
  const auto parts = split(spec.empty() ? std::string_view("notes") : spec, ',');
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::string_view part = parts[p];
    if (part == "notes" || part == "gl") {
      if (p != 0) throw InputError(at + "a preset (" + std::string(part) + ") must come first");
      out.rules = preset(part == "gl");
      continue;
    }
    const auto eq = part.find('=');
    if (eq == std::string_view::npos) {
      throw InputError(at + "'" + std::string(part) +
                       "' is neither a preset (notes, gl) nor RULE=VALUE");
    }
    const std::string_view name = part.substr(0, eq), value = part.substr(eq + 1);
    const RuleDescriptor* rule = nullptr;
    for (const RuleDescriptor& candidate : descriptors) {
      if (candidate.name == name) rule = &candidate;
    }
    if (!rule) {
      std::vector<std::string_view> names;
      for (const RuleDescriptor& info : descriptors) names.push_back(info.name);
      throw InputError(at + "unknown rule '" + std::string(name) + "'; rules are " + join(names));
    }
    int index = 0;
    while (index < rule->value_count && rule->labels[index] != value) ++index;
    if (index == rule->value_count) {
      throw InputError(at + "" + std::string(name) + " has no value '" + std::string(value) +
                       "'; values are " + join(rule->values()));
    }
    rule->set(out.rules, index);
    out.named.set(bit(rule->id));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> rule_settings(const PipelineRules& rules) {
  std::vector<std::pair<std::string, std::string>> settings;
  for (const RuleDescriptor& rule : descriptors) {
    settings.emplace_back(std::string(rule.name), std::string(rule.labels[rule.get(rules)]));
  }
  return settings;
}

std::string describe_rules(const PipelineRules& rules) {
  std::string out;
  for (const RuleDescriptor& rule : descriptors) {
    if (!out.empty()) out += ',';
    out += rule.setting(rule.get(rules));
  }
  return out;
}

std::string rule_spec(const PipelineRules& rules) {
  auto differences = [&](const PipelineRules& preset) {
    std::string out;
    for (const RuleDescriptor& rule : descriptors) {
      if (rule.get(rules) != rule.get(preset)) out += ',' + rule.setting(rule.get(rules));
    }
    return out;
  };
  const std::string from_notes = differences(notes_rules()), from_gl = differences(gl_rules());
  return from_gl.size() < from_notes.size() ? "gl" + from_gl : "notes" + from_notes;
}

std::string comparison_name(const std::string& a_rules, const std::string& b_rules) {
  if (a_rules == "notes" && b_rules == "gl") return notes_against_gl;
  if (a_rules == b_rules && a_rules == "notes") return "both on the notes' rules";
  if (a_rules == b_rules && a_rules == "gl") return "both on GL's rules";
  return "A on " + a_rules + ", B on " + b_rules;
}

}  // namespace pipediff
