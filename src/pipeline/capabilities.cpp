// Holding requests against what a pipeline can do: every message about it is here.
#include "pipeline/capabilities.h"

#include "base/error.h"

namespace pipediff {
namespace {

std::string join_values(const RuleDescriptor& rule, const std::vector<int>& values) {
  std::string out;
  for (int v : values) out += (out.empty() ? "" : ", ") + std::string(rule.labels[v]);
  return out;
}

// "--rules: gl-shader cannot follow coverage=rakes; it can do coverage=pixel-centre"
std::string rule_refusal(const PipelineCapabilities& pipeline, const RuleDescriptor& rule,
                         int value) {
  return "--rules: " + std::string(pipeline.pipeline) + " cannot follow " + rule.setting(value) +
         "; it can do " + std::string(rule.name) + "=" +
         join_values(rule, pipeline.rules.values(rule.id));
}

}  // namespace

RuleSupport RuleSupport::everything() {
  RuleSupport support;
  for (const RuleDescriptor& rule : rule_descriptors()) support.any(rule.id);
  support.declared_.reset();
  return support;
}

RuleSupport RuleSupport::notes_only() {
  RuleSupport support;
  for (const RuleDescriptor& rule : rule_descriptors()) support.only(rule.id, rule.notes_value);
  support.declared_.reset();
  return support;
}

RuleSupport& RuleSupport::only(RuleId rule, int value) {
  values_[bit(rule)] = std::uint8_t(1u << value);
  declared_.set(bit(rule));
  return *this;
}

RuleSupport& RuleSupport::any(RuleId rule) {
  values_[bit(rule)] = std::uint8_t((1u << describe(rule).value_count) - 1u);
  declared_.set(bit(rule));
  return *this;
}

bool RuleSupport::follows(const PipelineRules& rules) const {
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (!follows(rule.id, rule.get(rules))) return false;
  }
  return true;
}

std::vector<int> RuleSupport::values(RuleId rule) const {
  std::vector<int> out;
  for (int v = 0; v < describe(rule).value_count; ++v) {
    if (follows(rule, v)) out.push_back(v);
  }
  return out;
}

RuleRequest fit_rules(const RuleSpec& spec, const PipelineCapabilities& pipeline) {
  RuleRequest request{spec.rules, {}};
  for (const RuleDescriptor& rule : rule_descriptors()) {
    const int wanted = rule.get(spec.rules);
    if (pipeline.rules.follows(rule.id, wanted)) continue;
    if (spec.named.test(bit(rule.id))) throw InputError(rule_refusal(pipeline, rule, wanted));
    // A preset goes as far as the pipeline can follow it; say where it stopped.
    const int fallback = pipeline.rules.values(rule.id).front();
    rule.set(request.rules, fallback);
    request.kept.push_back(rule.setting(fallback) + " (" + std::string(pipeline.pipeline) +
                           " cannot do " + std::string(rule.labels[wanted]) + ")");
  }
  return request;
}

RuleRequest fit_rules(std::string_view spec, const PipelineCapabilities& pipeline) {
  return fit_rules(parse_rules(spec), pipeline);
}

std::vector<std::string> refusals(const PipelineCapabilities& pipeline,
                                  const RenderRequest& request) {
  std::vector<std::string> out;
  const std::string name(pipeline.pipeline);
  if (!pipeline.can_shade(request.shading)) {
    out.push_back(name + " cannot do " + shading_name(request.shading) + " shading; " +
                  std::string(pipeline.shading_limit));
  }
  if (request.wireframe && !pipeline.wireframe) {
    out.push_back("--wireframe: " + std::string(pipeline.wireframe_limit));
  }
  if (request.shadows.enabled && !pipeline.shadows) {
    out.push_back("--shadows: " + std::string(pipeline.shadows_limit));
  }
  for (const RuleDescriptor& rule : rule_descriptors()) {
    const int value = rule.get(request.rules);
    if (!pipeline.rules.follows(rule.id, value)) out.push_back(rule_refusal(pipeline, rule, value));
  }
  return out;
}

void check_request(const PipelineCapabilities& pipeline, const RenderRequest& request) {
  const std::vector<std::string> reasons = refusals(pipeline, request);
  if (!reasons.empty()) throw InputError(reasons.front());
}

}  // namespace pipediff
