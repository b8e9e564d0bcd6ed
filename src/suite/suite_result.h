// What a suite run found: each case's outcome with its figures, and the run as a whole. The
// runner fills it, the reports (JUnit XML, JSON, HTML) read it, and `suite --merge` rebuilds it
// from the JSON of several shards.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pipediff {

// The outcomes of the Khronos CTS, as deqp-runner reports them.
enum class Outcome {
  pass,
  fail,
  not_supported,    // a side refuses the case (its shading, a rule): not a failure
  quality_warning,  // beyond the policy but within the looser warn policy
  flake,            // failed, then passed when run again
  internal_error,   // the case could not be run: a GL error, a crash, a bad golden
  timeout,          // the case ran past its time limit and was killed
};
// "Pass", "Fail", "NotSupported", "QualityWarning", "Flake", "InternalError", "Timeout".
std::string_view outcome_name(Outcome outcome);
// Throws InputError for a name that is not one of the above.
Outcome parse_outcome(std::string_view name);
// Fail, InternalError and Timeout: the outcomes that fail a run unless a baseline expects them.
bool is_failure(Outcome outcome);

// The comparison's figures, when the case got as far as comparing.
struct CaseFigures {
  int width = 0, height = 0;
  int max_abs = 0;
  double mean_abs = 0.0;
  std::size_t pixels_differing = 0, pixels_over_tolerance = 0;
  double fraction_over_tolerance = 0.0;
  std::optional<std::size_t> coverage, visibility, shading;  // when both sides had ids
};

// The longest case message kept; a command's last line in one is cut at 200 bytes.
constexpr std::size_t max_case_message_bytes = 1000;

struct CaseResult {
  std::string name;   // group.case, unique in the manifest: what --filter and baselines match
  std::string group;  // the manifest's group name (JUnit's classname)
  std::string a, b;   // each side in words: "cpu-raster (gl)", "golden goldens/x.png", "command"
  Outcome outcome = Outcome::pass;
  double seconds = 0.0;  // wall time of the case, reruns included
  // One line: why it did not pass (the limit it passed, the refusal, the signal), or the
  // figures of a pass. At most max_case_message_bytes (and a note of its whole length): a
  // command that prints a megabyte on one line does not make every report a megabyte longer.
  std::string message;
  std::optional<CaseFigures> figures;
  // The case's diff folder (a.png, b.png, composite.png, report.html, ...) relative to the
  // run's --out folder; empty when none was written (passing cases write none).
  std::string folder;
  std::string gl_version;  // the GL version string of a GL side, empty for CPU-only cases
};

// A case's outcome against the baseline of expected outcomes.
enum class BaselineStatus {
  as_expected,  // not a failure, or a failure the baseline lists with this outcome
  new_failure,  // a failure the baseline does not list (or lists with another outcome)
  fixed,        // the baseline lists a failure, the case no longer fails
};

// Which cases a run drew, of which manifest and under which policies: what `suite --merge`
// holds its shards to, so that a missing shard, a shard of another manifest or one run under
// other policies is refused instead of passing for a whole run.
struct RunIdentity {
  int shard = 1, shards = 1;     // --shard K/N; 1/1 for a run of every chosen case
  std::size_t cases_in_all = 0;  // the cases --filter chose, before --shard split them
  std::string
      cases_digest;  // of those cases' definitions (sides, scenes, sizes...), policies left out
  std::string policy_digest;  // of their policies and warn policies
};

struct SuiteResult {
  std::string manifest;            // the manifest's path as given
  std::string version;             // pipediff's version
  std::optional<RunIdentity> run;  // what the run drew; absent in results of an older pipediff
  double seconds = 0.0;            // the run's wall time
  std::vector<CaseResult> cases;   // in the manifest's order
  std::vector<BaselineStatus> baseline;  // per case, parallel to cases; empty without a baseline
};

}  // namespace pipediff
