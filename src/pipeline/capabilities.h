// What a pipeline can do, declared once per pipeline (its shadings, wireframe, shadows, the rule
// values it follows, whether it needs a GL context), and the one place that holds a request
// against it: fit_rules for the command line's presets, refusals() for everything else, with
// every message a user can see for it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/render_request.h"
#include "pipeline/rules.h"

namespace pipediff {

// The rule values a renderer follows: per rule, a set of values. A pipeline declares every rule
// with only() or any(), so that a new rule makes each pipeline say what it does with it
// (tests/unit/registry/rule_checklist_test.cpp holds them to it).
class RuleSupport {
 public:
  // Nothing followed, nothing declared.
  RuleSupport() = default;
  // Every value of every rule, or each rule at its notes value only; declaring none (for tests).
  static RuleSupport everything();
  static RuleSupport notes_only();

  // Rule `rule` at `value` only: only(Coverage::pixel_centre).
  template <class Value>
  RuleSupport& only(Value value) {
    return only(rule_of(value), int(value));
  }
  RuleSupport& only(RuleId rule, int value);
  // Every value of `rule`.
  RuleSupport& any(RuleId rule);

  bool declares(RuleId rule) const { return declared_.test(bit(rule)); }
  bool follows(RuleId rule, int value) const { return (values_[bit(rule)] >> value) & 1u; }
  bool follows(const PipelineRules& rules) const;
  // The values of `rule` followed, lowest first.
  std::vector<int> values(RuleId rule) const;

 private:
  std::array<std::uint8_t, rule_count> values_{};  // bit v: value v is followed
  RuleSet declared_;
};

struct PipelineCapabilities {
  std::string_view pipeline;                       // its name, as the README gives it
  std::string_view description;                    // one line for --help
  std::array<bool, 3> shadings{true, true, true};  // indexed by Shading
  std::string_view shading_limit = {};  // why a refused shading mode is refused, and what to use
  bool wireframe = true;
  std::string_view wireframe_limit = {};
  bool shadows = false;
  std::string_view shadows_limit = {};
  bool lines_and_points = true;  // draws OBJ `l` and `p` elements
  std::string_view lines_and_points_limit = {};
  RuleSupport rules;
  bool gl_context = false;  // renders through a GL context (--context egl|osmesa)
  // The largest specular exponent (MTL Ns) drawn as given; larger ones are drawn with this one.
  float max_shininess = std::numeric_limits<float>::infinity();

  bool draws_shininess(float ns) const { return ns <= max_shininess; }

  bool can_shade(Shading shading) const { return shadings[std::size_t(shading)]; }
};

// A --rules specification fitted to a pipeline: a preset is applied as far as the pipeline can
// follow it, each rule held at another value listed in `kept` ("coverage=rakes (cpu-raster
// cannot do pixel-centre)"); a rule named explicitly with a value the pipeline cannot follow
// is refused with an InputError naming it.
struct RuleRequest {
  PipelineRules rules;            // what the renderer will actually do
  std::vector<std::string> kept;  // rules held at another value than the preset's
};
RuleRequest fit_rules(const RuleSpec& spec, const PipelineCapabilities& pipeline);
RuleRequest fit_rules(std::string_view spec, const PipelineCapabilities& pipeline);

// Every reason the pipeline cannot draw the request as asked, one line each, in a fixed order
// (shading, wireframe, shadows, then each rule in table order); empty when it can.
std::vector<std::string> refusals(const PipelineCapabilities& pipeline,
                                  const RenderRequest& request);

// Throws InputError with the first of refusals(), if any.
void check_request(const PipelineCapabilities& pipeline, const RenderRequest& request);

}  // namespace pipediff
