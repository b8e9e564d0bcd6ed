// The rule table, the presets and the parsing of --rules.
#include <gtest/gtest.h>

#include "base/error.h"
#include "pipeline/rules.h"

using namespace pipediff;

namespace {

// A renderer that follows only the notes, except both face choices.
bool notes_only(std::size_t rule, int value) {
  return rule_table()[rule].name == "faces" || value == rule_table()[rule].notes_value;
}
bool everything(std::size_t, int) { return true; }

}  // namespace

TEST(PipelineRules, PresetsMatchTheDesignTable) {
  const PipelineRules notes = notes_rules();
  EXPECT_EQ(notes.coverage, Coverage::rakes);
  EXPECT_EQ(notes.interpolation, Interpolation::affine);
  EXPECT_EQ(notes.near_plane, NearPlane::cull);
  EXPECT_EQ(notes.depth, DepthRule::inverse_z);
  EXPECT_EQ(notes.specular, Specular::reflected_ray);
  EXPECT_EQ(notes.falloff, Falloff::inverse_square);
  EXPECT_EQ(notes.ambient, Ambient::floor);
  EXPECT_EQ(notes.lines, Lines::dda);
  EXPECT_EQ(notes.transform, Transform::notes);
  EXPECT_EQ(notes, PipelineRules{});
  const PipelineRules gl = gl_rules();
  EXPECT_EQ(gl.coverage, Coverage::pixel_centre);
  EXPECT_EQ(gl.interpolation, Interpolation::perspective);
  EXPECT_EQ(gl.near_plane, NearPlane::clip);
  EXPECT_EQ(gl.depth, DepthRule::window_z24);
  EXPECT_EQ(gl.specular, Specular::half_vector);
  EXPECT_EQ(gl.falloff, Falloff::gl_attenuation);
  EXPECT_EQ(gl.ambient, Ambient::add);
  EXPECT_EQ(gl.colour_out, ColourOut::clamp_round_even);
  EXPECT_EQ(gl.flat, FlatPoint::provoking_vertex);
  EXPECT_EQ(gl.transform, Transform::matrix);
  EXPECT_EQ(gl.faces, Faces::all);  // the same choice on every side
}

TEST(PipelineRules, ExplicitValuesOverrideAPreset) {
  const RuleRequest r = resolve_rules("gl,faces=cull-back,specular=reflected", everything, "test");
  EXPECT_EQ(r.rules.faces, Faces::cull_back);
  EXPECT_EQ(r.rules.specular, Specular::reflected_ray);
  EXPECT_EQ(r.rules.coverage, Coverage::pixel_centre);
  EXPECT_TRUE(r.kept.empty());
}

TEST(PipelineRules, APresetGoesAsFarAsTheRendererCanAndSaysWhereItStopped) {
  const RuleRequest r = resolve_rules("gl", notes_only, "test");
  EXPECT_EQ(r.rules, notes_rules());
  // Every rule whose gl value differs from its notes value was kept at the notes value.
  std::size_t differing = 0;
  for (const RuleInfo& info : rule_table()) differing += info.gl_value != info.notes_value;
  EXPECT_EQ(r.kept.size(), differing);
  EXPECT_NE(r.kept[0].find("coverage=rakes"), std::string::npos) << r.kept[0];
}

TEST(PipelineRules, AnExplicitRuleTheRendererCannotFollowIsRefused) {
  try {
    resolve_rules("coverage=pixel-centre", notes_only, "cpu-raster");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cpu-raster cannot follow coverage=pixel-centre"),
              std::string::npos)
        << e.what();
  }
}

TEST(PipelineRules, UnknownNamesAndValuesListTheValidOnes) {
  EXPECT_THROW(resolve_rules("colour=banana", everything, "t"), InputError);
  EXPECT_THROW(resolve_rules("shading=phong", everything, "t"), InputError);
  EXPECT_THROW(resolve_rules("faces=all,gl", everything, "t"), InputError);
  EXPECT_THROW(resolve_rules("opengl", everything, "t"), InputError);
  try {
    resolve_rules("near=maybe", everything, "t");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("values are cull, clip"), std::string::npos) << e.what();
  }
}

TEST(PipelineRules, DescribeNamesEveryRuleInTableOrder) {
  EXPECT_EQ(describe_rules(notes_rules()),
            "coverage=rakes,interpolation=affine,near=cull,depth=inverse-z,faces=all,"
            "specular=reflected,falloff=inverse-square,ambient=floor,colour=clamp-truncate,"
            "texture=nearest,lines=dda,flat=centroid,transform=notes,intersect=notes");
}
