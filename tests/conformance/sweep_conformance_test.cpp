// The 1-step claim on views nobody chose: a fixed-seed sweep of 256 random cases over every
// model the sweep knows (the built-in scenes, assimp-testmodels, the bunny, the generated
// meshes: vertex colours, textures, slivers, lights), cpu-raster with the `gl` rules against
// gl-shader or gl-fixed on Mesa's llvmpipe. Every case must meet the target: no coverage or
// visibility difference, max_abs <= 1, at most 0.1% of its pixels. The figures belong to one
// Mesa version; another fails loudly, naming itself. `pipediff sweep --models all --cases 2000`
// is the same run at ten times the size (docs/pipelines.md gives its figures).
#include <gtest/gtest.h>

#include <cstdio>

#include "expected_mesa.h"
#include "sweep/sweep.h"
#include "sweep/sweep_models.h"
#include "temp_dir.h"

using namespace pipediff;

namespace {

using test::expected_mesa;
constexpr std::uint64_t seed = 20261218;
constexpr int cases = 256;

}  // namespace

TEST(ConformanceSweep, EveryRandomCaseMeetsTheOneStepTarget) {
  TempDir dir;
  SweepOptions options;
  std::vector<std::string> left_out;
  options.models = resolve_sweep_models({"all"}, dir.file(""), left_out);
  ASSERT_GE(options.models.size(), 30u) << "assimp-testmodels and the bunny: scripts/setup.sh";
  options.cases = cases;
  options.seed = seed;
  const SweepResult result = run_sweep(options);
  ASSERT_NE(result.gl_version.find(expected_mesa), std::string::npos)
      << "this sweep's figures were measured on " << expected_mesa << "; this is "
      << result.gl_version << " (" << result.gl_renderer
      << "): run `pipediff sweep --models all --cases 2000` and look at every cause again";
  std::printf("%s", sweep_summary(result).c_str());
  for (const CaseOutcome& c : result.cases) {
    EXPECT_EQ(c.failure, Failure::none)
        << "case " << c.view.index << " (" << result.models[std::size_t(c.model)].name << ", "
        << c.view.pipeline << "): max_abs " << c.max_abs << " on " << c.differing
        << " pixels, coverage " << c.coverage << ", visibility " << c.visibility << c.error
        << "; reproduce: pipediff sweep --models all --cases " << cases << " --seed " << seed;
  }
}
