// The rule table and the parsing of --rules specifications.
#include "pipeline/rules.h"

#include "base/error.h"

namespace pipediff {
namespace {

template <class Enum>
int as_int(Enum e) {
  return static_cast<int>(e);
}

template <class Enum>
void assign(Enum& field, int value) {
  field = static_cast<Enum>(value);
}

// Calls f(field) for the rule at `index`; the order is rule_table()'s.
template <class Rules, class F>
void with_rule(Rules& r, std::size_t index, F&& f) {
  switch (index) {
    case 0: return f(r.coverage);
    case 1: return f(r.interpolation);
    case 2: return f(r.near_plane);
    case 3: return f(r.depth);
    case 4: return f(r.faces);
    case 5: return f(r.specular);
    case 6: return f(r.falloff);
    case 7: return f(r.ambient);
    case 8: return f(r.colour_out);
    case 9: return f(r.texture);
    case 10: return f(r.lines);
    case 11: return f(r.flat);
    case 12: return f(r.transform);
    case 13: return f(r.intersect);
  }
}

std::string join(const std::vector<std::string_view>& items) {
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

}  // namespace

const std::vector<RuleInfo>& rule_table() {
  // clang-format off
  static const std::vector<RuleInfo> table = {
      {"coverage", {"rakes", "pixel-centre"}, 0, 1,
       "which pixels a triangle fills: the notes' rakes (3.3) or GL's pixel-centre sampling"},
      {"interpolation", {"affine", "perspective"}, 0, 1,
       "attributes across a triangle: affine in screen space (3.3.1) or perspective-correct"},
      {"near", {"cull", "clip"}, 0, 1,
       "a triangle with a vertex behind the camera: culled (3.5) or clipped"},
      {"depth", {"inverse-z", "window-z24"}, 0, 1,
       "the depth test: 1/|z| as float, larger wins (3.4.1), or 24-bit window z"},
      {"faces", {"all", "cull-back"}, 0, 0,
       "back-face culling: off or on, the same choice on every side"},
      {"specular", {"reflected", "half-vector"}, 0, 1,
       "specular term: reflected ray (R.V)^n (5.3) or half vector (N.H)^n gated by N.L > 0"},
      {"falloff", {"inverse-square", "gl"}, 0, 1,
       "light falloff: S / (4 pi d^2) (5.1) or 1 / (kc + kl d + kq d^2)"},
      {"ambient", {"floor", "add"}, 0, 1,
       "ambient light (5.4): a floor max(I, a) or an added term"},
      {"colour", {"clamp-truncate", "round-even"}, 0, 1,
       "float to 8 bits: clamp per pixel and truncate, or clamp per vertex and round to even"},
      {"texture", {"nearest", "gl-nearest", "gl-bilinear"}, 0, 1,
       "texture lookup: nearest by floor(uv * size), or GL texel centres (nearest, bilinear)"},
      {"lines", {"dda", "gl"}, 0, 1,
       "wireframe lines: the DDA of 3.2 with max(2, |dx|, |dy|) steps, or GL's rasterisation"},
      {"flat", {"centroid", "provoking-vertex"}, 0, 1,
       "flat shading lights a face once: at its centroid, or at its last vertex as GL_FLAT"},
      {"transform", {"notes", "matrix"}, 0, 1,
       "vertex to pixel: camera space (2.3) then 3.4's formula, or GL's one 4x4 matrix, 1/w, viewport"},
      {"intersect", {"notes", "moller-trumbore"}, 0, 1,
       "cpu-ray's ray/triangle test: the notes' matrix solve (4) or Moller-Trumbore; rasterisers ignore it"},
  };
  // clang-format on
  return table;
}

PipelineRules notes_rules() {
  PipelineRules rules;
  for (std::size_t i = 0; i < rule_table().size(); ++i)
    set_rule_value(rules, i, rule_table()[i].notes_value);
  return rules;
}

PipelineRules gl_rules() {
  PipelineRules rules;
  for (std::size_t i = 0; i < rule_table().size(); ++i)
    set_rule_value(rules, i, rule_table()[i].gl_value);
  return rules;
}

int rule_value(const PipelineRules& rules, std::size_t rule) {
  int value = -1;
  with_rule(rules, rule, [&](const auto& field) { value = as_int(field); });
  return value;
}

void set_rule_value(PipelineRules& rules, std::size_t rule, int value) {
  with_rule(rules, rule, [&](auto& field) { assign(field, value); });
}

RuleRequest resolve_rules(std::string_view spec, const RuleSupport& support,
                          std::string_view renderer_name) {
  const auto& table = rule_table();
  RuleRequest request{notes_rules(), {}};
  std::vector<bool> named(table.size(), false);

  auto apply_preset = [&](bool gl) {
    for (std::size_t i = 0; i < table.size(); ++i) {
      const int wanted = gl ? table[i].gl_value : table[i].notes_value;
      set_rule_value(request.rules, i, wanted);
    }
  };

  const auto parts = split(spec.empty() ? std::string_view("notes") : spec, ',');
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::string_view part = parts[p];
    if (part == "notes" || part == "gl") {
      if (p != 0) throw InputError("--rules: a preset (" + std::string(part) + ") must come first");
      apply_preset(part == "gl");
      continue;
    }
    const auto eq = part.find('=');
    if (eq == std::string_view::npos) {
      throw InputError("--rules: '" + std::string(part) +
                       "' is neither a preset (notes, gl) nor RULE=VALUE");
    }
    const std::string_view name = part.substr(0, eq), value = part.substr(eq + 1);
    std::size_t rule = 0;
    while (rule < table.size() && table[rule].name != name) ++rule;
    if (rule == table.size()) {
      std::vector<std::string_view> names;
      for (const auto& info : table) names.push_back(info.name);
      throw InputError("--rules: unknown rule '" + std::string(name) + "'; rules are " +
                       join(names));
    }
    const auto& values = table[rule].values;
    int index = 0;
    while (index < int(values.size()) && values[index] != value) ++index;
    if (index == int(values.size())) {
      throw InputError("--rules: " + std::string(name) + " has no value '" + std::string(value) +
                       "'; values are " + join(values));
    }
    if (!support(rule, index)) {
      std::vector<std::string_view> possible;
      for (int v = 0; v < int(values.size()); ++v) {
        if (support(rule, v)) possible.push_back(values[v]);
      }
      throw InputError("--rules: " + std::string(renderer_name) + " cannot follow " +
                       std::string(part) + "; it can do " + std::string(name) + "=" +
                       join(possible));
    }
    set_rule_value(request.rules, rule, index);
    named[rule] = true;
  }

  // A preset goes as far as the renderer can follow it; say where it stopped.
  for (std::size_t i = 0; i < table.size(); ++i) {
    const int wanted = rule_value(request.rules, i);
    if (named[i] || support(i, wanted)) continue;
    int fallback = 0;
    while (fallback < int(table[i].values.size()) && !support(i, fallback)) ++fallback;
    set_rule_value(request.rules, i, fallback);
    request.kept.push_back(
        std::string(table[i].name) + "=" + std::string(table[i].values[fallback]) + " (" +
        std::string(renderer_name) + " cannot do " + std::string(table[i].values[wanted]) + ")");
  }
  return request;
}

std::string describe_rules(const PipelineRules& rules) {
  std::string out;
  const auto& table = rule_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i) out += ',';
    out.append(table[i].name).append("=").append(table[i].values[rule_value(rules, i)]);
  }
  return out;
}

}  // namespace pipediff
