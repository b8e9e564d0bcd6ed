// Capabilities: a preset fitted to what a pipeline can follow, and the one list of refusals.
#include <gtest/gtest.h>

#include "base/error.h"
#include "pipeline/capabilities.h"

using namespace pipediff;

namespace {

// A pipeline that follows only the notes, except both face choices, and no Phong.
PipelineCapabilities notes_only() {
  PipelineCapabilities p;
  p.pipeline = "test";
  p.rules = RuleSupport::notes_only().any(RuleId::faces);
  p.shadings = {true, true, false};
  p.shading_limit = "it lights vertices only";
  p.wireframe = false;
  p.wireframe_limit = "it fills triangles only";
  p.shadows_limit = "it casts none";
  return p;
}

PipelineCapabilities everything() {
  PipelineCapabilities p;
  p.pipeline = "all";
  p.rules = RuleSupport::everything();
  return p;
}

}  // namespace

TEST(RuleSupport, OnlyAndAnySetValuesOfOneRule) {
  RuleSupport s = RuleSupport::everything().only(Coverage::pixel_centre).only(Lines::gl);
  EXPECT_TRUE(s.follows(RuleId::coverage, int(Coverage::pixel_centre)));
  EXPECT_FALSE(s.follows(RuleId::coverage, int(Coverage::rakes)));
  EXPECT_FALSE(s.follows(RuleId::lines, int(Lines::dda)));
  EXPECT_TRUE(s.follows(RuleId::texture, int(TextureFilter::gl_bilinear)));
  EXPECT_EQ(s.values(RuleId::texture), (std::vector<int>{0, 1, 2}));
  s.any(RuleId::coverage);
  EXPECT_TRUE(s.follows(RuleId::coverage, int(Coverage::rakes)));
  EXPECT_TRUE(RuleSupport::notes_only().follows(notes_rules()));
  EXPECT_FALSE(RuleSupport::notes_only().follows(gl_rules()));
  EXPECT_TRUE(RuleSupport::everything().follows(gl_rules()));
}

TEST(FitRules, APresetGoesAsFarAsThePipelineCanAndSaysWhereItStopped) {
  const RuleRequest r = fit_rules("gl", notes_only());
  EXPECT_EQ(r.rules, notes_rules());
  // Every rule whose gl value differs from its notes value was kept at the notes value.
  std::size_t differing = 0;
  for (const RuleDescriptor& rule : rule_descriptors())
    differing += rule.gl_value != rule.notes_value;
  EXPECT_EQ(r.kept.size(), differing);
  EXPECT_EQ(r.kept[0], "coverage=rakes (test cannot do pixel-centre)");
  EXPECT_TRUE(fit_rules("gl,faces=cull-back", everything()).kept.empty());
  EXPECT_EQ(fit_rules("gl,faces=cull-back", notes_only()).rules.faces, Faces::cull_back);
}

TEST(FitRules, AnExplicitRuleThePipelineCannotFollowIsRefused) {
  try {
    fit_rules("coverage=pixel-centre", notes_only());
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--rules: test cannot follow coverage=pixel-centre; it can do coverage=rakes");
  }
}

TEST(Refusals, EveryUnsupportedPartOfARequestIsNamedInOrder) {
  RenderRequest request;
  request.shading = Shading::gouraud;
  EXPECT_TRUE(refusals(notes_only(), request).empty());
  request.shading = Shading::phong;
  request.wireframe = true;
  request.shadows.enabled = true;
  request.rules.coverage = Coverage::pixel_centre;
  request.rules.texture = TextureFilter::gl_bilinear;
  const std::vector<std::string> reasons = refusals(notes_only(), request);
  ASSERT_EQ(reasons.size(), 5u);
  EXPECT_EQ(reasons[0], "test cannot do phong shading; it lights vertices only");
  EXPECT_EQ(reasons[1], "--wireframe: it fills triangles only");
  EXPECT_EQ(reasons[2], "--shadows: it casts none");
  EXPECT_EQ(reasons[3],
            "--rules: test cannot follow coverage=pixel-centre; it can do coverage=rakes");
  EXPECT_EQ(reasons[4],
            "--rules: test cannot follow texture=gl-bilinear; it can do texture=nearest");
  EXPECT_THROW(check_request(notes_only(), request), InputError);
  request.shadows.enabled = false;
  request.wireframe = false;
  request.shading = Shading::flat;
  EXPECT_EQ(refusals(everything(), request).size(), 0u);
  EXPECT_NO_THROW(check_request(everything(), request));
}
