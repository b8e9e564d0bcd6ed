// A conformance sweep: random views of many models, each drawn by cpu-raster and by a GL
// pipeline under the `gl` rules, held to the 1-step target. `pipediff sweep` runs one; the
// conformance tests run a fixed-seed one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "compare/compare.h"
#include "sweep/random_view.h"
#include "sweep/sweep_models.h"

namespace pipediff {

// The 1-step target: no coverage or visibility difference, no channel more than one step
// apart, at most 0.1% of the pixels differing.
bool meets_one_step_target(const CompareResult& r);

// Why a case failed, the first that applies, in this order.
enum class Failure : std::uint8_t {
  none,
  error,       // the case could not be drawn (a refusal, a GL error)
  coverage,    // a pixel covered on one side only
  visibility,  // a different triangle won a pixel
  shading,     // the same triangle, a colour more than one step apart
  spread,      // one step at most, on more than 0.1% of the pixels
};
std::string_view failure_name(Failure failure);

struct CaseOutcome {
  SweepCase view;
  int model = 0;  // index into SweepResult::models
  int max_abs = 0;
  std::size_t differing = 0, coverage = 0, visibility = 0, shading = 0;
  double fraction = 0.0;  // differing / pixels
  Failure failure = Failure::none;
  std::string error;
};

struct SweepResult {
  std::uint64_t seed = 0;
  std::vector<SweepModel> models;
  std::vector<std::string> left_out;  // models of a set that could not be swept, with why
  std::vector<CaseOutcome> cases;     // by case index
  std::string gl_version, gl_renderer;
  std::size_t failing() const;
};

struct SweepOptions {
  std::vector<SweepModel> models;
  int cases = 100;
  std::uint64_t seed = 1;
  std::string context = "egl";
  int threads = 0;  // the renderers' (registry.h): 0 for the machine's cores
  // After each case: cases done, cases in all, cases failing so far.
  std::function<void(int, int, std::size_t)> progress;
};

// Case i views model i mod M. Each model is loaded once and its cases drawn in turn; a GL
// pipeline that cannot be started throws InputError before any case is drawn.
SweepResult run_sweep(const SweepOptions& options);

// The table the run ends with: per model and all (cases, pass, worst max_abs and share of
// pixels), then the failing cases by cause with each cause's worst case.
std::string sweep_summary(const SweepResult& result);

// Every case with its view and figures, as JSON.
std::string sweep_json(const SweepResult& result);

}  // namespace pipediff
