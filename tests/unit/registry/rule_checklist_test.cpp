// The checklist of docs/adding-a-rule.md, held for every rule of the table: its labels and
// meaning, its section in docs/pipelines.md, a declaration in every pipeline's capabilities that
// some pipeline can follow each value with, and the tests that show its effect. A rule added to
// RuleId and the descriptors without the rest fails here, naming what it lacks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "registry/registry.h"

using namespace pipediff;

namespace {

// The tests that show each rule's effect, at least one each; a new rule needs its own line here
// (and the tests).
const std::map<RuleId, std::vector<std::string>> rule_tests = {
    {RuleId::coverage,
     {"Rakes.TwoTrianglesSharingADiagonalBothFillIt",
      "PixelCentres.ASquareCutAlongItsDiagonalIsCoveredExactlyOnce"}},
    {RuleId::interpolation,
     {"GlPipelines.AffineAndPerspectiveInterpolationDifferAndEachMatchesTheCpuSide"}},
    {RuleId::near_plane,
     {"CpuRaster.ATriangleCrossingTheNearPlaneIsClippedUnderTheGlRule",
      "CpuRay.NearRuleCullsOrClipsATriangleThroughTheCameraPlane"}},
    {RuleId::depth,
     {"CpuRaster.WindowDepthOrdersLikeInverseDepth", "Z24Depth.AHalfStepRoundsToEven"}},
    {RuleId::faces, {"CpuRaster.BackFaceCullingIsAChoice"}},
    {RuleId::specular,
     {"Lighting.ReflectedRaySpecularByHand", "Lighting.HalfVectorSpecularIsGatedByTheLightsSide"}},
    {RuleId::falloff,
     {"Lighting.ProximityFallsWithTheSquareOfDistance", "Lighting.GlAttenuationByHand"}},
    {RuleId::ambient, {"Lighting.AmbientIsAFloorOrAnAddition"}},
    {RuleId::colour_out,
     {"Colour.RoundToNearestEvenAtExactHalves",
      "GlPipelines.NearFacesAndColourRulesHaveTheirEffectOnBothSides"}},
    {RuleId::texture,
     {"TextureSampling.BilinearWeighsTheFourTexelsAroundTheCentre", "GlPipelines.TextureLookups"}},
    {RuleId::lines, {"Line.StepCountsByHand", "GlLine.TheDiamondExitRuleLeavesOutTheLastPixel"}},
    {RuleId::flat, {"GlPipelines.FlatShadingLightsTheCentroidOrTheProvokingVertexOnBothSides"}},
    {RuleId::transform,
     {"CpuRaster.TheMatrixTransformCoversWhatTheNotesStepsCover",
      "ClipSpace.MatrixDivideAndViewportLandWhereTheNotesProjectionDoes"}},
    {RuleId::intersect,
     {"CpuRay.BothIntersectionMethodsDrawTheSamePicture",
      "RayIntersectAgreement.NotesAndMollerTrumboreAgreeOnRandomRays"}},
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// "Suite.Name" of every TEST, TEST_F and TEST_P in the tests' sources.
std::set<std::string> tests_in_the_tree() {
  std::set<std::string> names;
  const std::regex test(R"(TEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\))");
  const std::filesystem::path root = std::filesystem::path(PIPEDIFF_SOURCE_DIR) / "tests";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".cpp") continue;
    const std::string text = read_text(entry.path());
    for (std::sregex_iterator m(text.begin(), text.end(), test), end; m != end; ++m) {
      names.insert((*m)[1].str() + "." + (*m)[2].str());
    }
  }
  return names;
}

}  // namespace

TEST(RuleChecklist, EveryRuleHasItsLabelsAndMeaning) {
  std::set<std::string_view> names;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    const std::string name(rule.name);
    EXPECT_TRUE(std::regex_match(name, std::regex("[a-z]+(-[a-z0-9]+)*"))) << name;
    EXPECT_TRUE(names.insert(rule.name).second) << name << " named twice";
    EXPECT_GE(rule.value_count, 2) << name << ": a rule is a choice of at least two values";
    std::set<std::string_view> labels;
    for (int v = 0; v < rule.value_count; ++v) {
      EXPECT_FALSE(rule.labels[v].empty()) << name << " value " << v << " has no label";
      EXPECT_TRUE(labels.insert(rule.labels[v]).second) << name << ": label twice";
    }
    EXPECT_LT(rule.notes_value, rule.value_count) << name;
    EXPECT_LT(rule.gl_value, rule.value_count) << name;
    EXPECT_FALSE(rule.meaning.empty()) << name << " has no meaning for --help";
    EXPECT_FALSE(rule.notes_section.empty()) << name << " cites no section of the notes";
  }
}

TEST(RuleChecklist, EveryRuleHasItsSectionInTheDocs) {
  const std::string docs =
      read_text(std::filesystem::path(PIPEDIFF_SOURCE_DIR) / "docs" / "pipelines.md");
  ASSERT_FALSE(docs.empty());
  for (const RuleDescriptor& rule : rule_descriptors()) {
    const std::regex heading("\n## " + std::string(rule.name) + "(:|\n)");
    EXPECT_TRUE(std::regex_search(docs, heading))
        << "docs/pipelines.md has no section '## " << rule.name << ": ...'";
  }
}

TEST(RuleChecklist, EveryPipelineDeclaresEveryRuleAndEveryValueHasAPipeline) {
  for (const RuleDescriptor& rule : rule_descriptors()) {
    std::vector<bool> followed(rule.value_count, false);
    for (const PipelineCapabilities* pipeline : pipelines()) {
      EXPECT_TRUE(pipeline->rules.declares(rule.id))
          << pipeline->pipeline << " does not declare what it does with " << rule.name;
      EXPECT_FALSE(pipeline->rules.values(rule.id).empty())
          << pipeline->pipeline << " follows no value of " << rule.name;
      for (int v : pipeline->rules.values(rule.id)) followed[v] = true;
    }
    for (int v = 0; v < rule.value_count; ++v) {
      EXPECT_TRUE(followed[v]) << "no pipeline follows " << rule.setting(v);
    }
    // cpu-raster, the reference, follows every value of the rasteriser's rules.
    if (rule.stage != RuleStage::ray) {
      EXPECT_EQ(find_pipeline("cpu-raster").rules.values(rule.id).size(),
                std::size_t(rule.value_count))
          << rule.name;
    }
  }
}

TEST(RuleChecklist, EveryRuleHasTestsThatShowItsEffect) {
  const std::set<std::string> tests = tests_in_the_tree();
  ASSERT_GT(tests.size(), 100u);
  for (const RuleDescriptor& rule : rule_descriptors()) {
    const auto listed = rule_tests.find(rule.id);
    if (listed == rule_tests.end() || listed->second.empty()) {
      ADD_FAILURE() << rule.name << " has no tests listed in rule_tests";
      continue;
    }
    for (const std::string& test : listed->second) {
      EXPECT_TRUE(tests.count(test)) << rule.name << ": no test " << test << " in tests/";
    }
  }
}
