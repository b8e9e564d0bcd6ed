// The rule descriptors, the presets and the parsing of --rules.
#include <gtest/gtest.h>

#include "base/error.h"
#include "pipeline/rules.h"

using namespace pipediff;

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

TEST(PipelineRules, EachDescriptorReadsAndWritesItsOwnMemberOnly) {
  for (const RuleDescriptor& rule : rule_descriptors()) {
    EXPECT_EQ(&describe(rule.id), &rule);
    for (int value = 0; value < rule.value_count; ++value) {
      PipelineRules rules;
      rule.set(rules, value);
      EXPECT_EQ(rule.get(rules), value) << rule.name;
      EXPECT_EQ(rule_value(rules, rule.id), value) << rule.name;
      // Every other rule keeps its notes value.
      for (const RuleDescriptor& other : rule_descriptors()) {
        if (other.id != rule.id) {
          EXPECT_EQ(other.get(rules), other.notes_value) << rule.name;
        }
      }
    }
  }
  // Spot checks of the member each id names, by hand.
  PipelineRules rules;
  set_rule_value(rules, RuleId::near_plane, 1);
  EXPECT_EQ(rules.near_plane, NearPlane::clip);
  set_rule_value(rules, RuleId::texture, 2);
  EXPECT_EQ(rules.texture, TextureFilter::gl_bilinear);
  set_rule_value(rules, RuleId::colour_out, 1);
  EXPECT_EQ(rules.colour_out, ColourOut::clamp_round_even);
}

TEST(PipelineRules, ValuesNameTheirRule) {
  EXPECT_EQ(rule_of(Coverage::pixel_centre), RuleId::coverage);
  EXPECT_EQ(rule_of(NearPlane::clip), RuleId::near_plane);
  EXPECT_EQ(rule_of(ColourOut::clamp_round_even), RuleId::colour_out);
  EXPECT_EQ(rule_of(Intersect::notes), RuleId::intersect);
  EXPECT_EQ(describe(RuleId::near_plane).name, "near");
  EXPECT_EQ(describe(RuleId::colour_out).name, "colour");
  EXPECT_EQ(describe(RuleId::texture).value_count, 3);
  EXPECT_EQ(describe(RuleId::coverage).setting(1), "coverage=pixel-centre");
  EXPECT_EQ(stage_name(describe(RuleId::intersect).stage), "ray");
}

TEST(PipelineRules, ExplicitValuesOverrideAPreset) {
  const RuleSpec r = parse_rules("gl,faces=cull-back,specular=reflected");
  EXPECT_EQ(r.rules.faces, Faces::cull_back);
  EXPECT_EQ(r.rules.specular, Specular::reflected_ray);
  EXPECT_EQ(r.rules.coverage, Coverage::pixel_centre);
  EXPECT_EQ(r.named.count(), 2u);
  EXPECT_TRUE(r.named.test(bit(RuleId::faces)));
  EXPECT_TRUE(r.named.test(bit(RuleId::specular)));
  EXPECT_EQ(parse_rules("").rules, notes_rules());
  EXPECT_TRUE(parse_rules("gl").named.none());
}

TEST(PipelineRules, UnknownNamesAndValuesListTheValidOnes) {
  EXPECT_THROW(parse_rules("colour=banana"), InputError);
  EXPECT_THROW(parse_rules("shading=phong"), InputError);
  EXPECT_THROW(parse_rules("faces=all,gl"), InputError);
  EXPECT_THROW(parse_rules("opengl"), InputError);
  try {
    parse_rules("near=maybe");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("values are cull, clip"), std::string::npos) << e.what();
  }
}

TEST(PipelineRules, DescribeNamesEveryRuleInTableOrder) {
  EXPECT_EQ(describe_rules(notes_rules()),
            "coverage=rakes,interpolation=affine,near=cull,depth=inverse-z,faces=all,"
            "specular=reflected,falloff=inverse-square,ambient=floor,colour=clamp-truncate,"
            "texture=nearest,lines=dda,flat=centroid,transform=notes,intersect=notes");
  for (const char* spec : {"notes", "gl", "gl,faces=cull-back,texture=gl-bilinear"}) {
    EXPECT_EQ(parse_rules(describe_rules(parse_rules(spec).rules)).rules, parse_rules(spec).rules);
  }
}

// A spec's errors name where it came from, not always the command line's flag.
TEST(Rules, ErrorsNameWhereTheSpecCameFrom) {
  for (const auto& [where, spec] :
       {std::pair{"--rules", "coverage=rake"}, std::pair{"set a.coverage=rake", "coverage=rake"},
        std::pair{"groups[2].rules", "gl,notes"}}) {
    try {
      parse_rules(spec, where);
      FAIL() << spec;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string(where) + ": ", 0), 0u) << e.what();
    }
  }
}
