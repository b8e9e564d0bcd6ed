// The suite's results as JSON (suite --json), read back (suite --merge joins the JSON of several
// shards), and merged. The keys are a contract other tools script against, as report.json's:
//   version, manifest, seconds (the run's wall time),
//   run {shard "K/N", cases_in_all, cases_digest, policy_digest} (RunIdentity),
//   counts {Pass, Fail, NotSupported, QualityWarning, Flake, InternalError, Timeout} (every
//     outcome, 0 included), baseline_counts {as_expected, new_failure, fixed} (with a baseline),
//   cases [{name, group, a, b, outcome, seconds, message, folder, gl_version,
//           figures (null when the case did not compare) {width, height, max_abs, mean_abs,
//             pixels_differing, pixels_over_tolerance, fraction_over_tolerance,
//             coverage, visibility, shading (null without ids)},
//           baseline (with a baseline: as_expected, new_failure or fixed)}]
#pragma once

#include <string>
#include <vector>

#include "suite/suite_result.h"

namespace pipediff {

// Indented; every field of every case. Bytes that are not UTF-8 are replaced (U+FFFD).
std::string suite_json(const SuiteResult& result);

// suite_json's text back as it was written. Throws InputError(file, 0, ...) naming the key at
// fault when the text is not JSON, lacks a key, holds a value of the wrong type or an unknown
// outcome, or its counts disagree with its cases. Keys it does not know are passed over.
SuiteResult parse_suite_json(const std::string& text, const std::string& file);

// One case as one line of JSON (the keys of suite_json's cases, without baseline), and back,
// checked as parse_suite_json checks it: what a worker process can send its parent.
std::string case_json_line(const CaseResult& result);
CaseResult parse_case_json(const std::string& text, const std::string& file);

// The shards' cases one after another, in the order given; seconds: the longest shard's.
// Baseline statuses are kept when every shard with cases has them, else dropped (the caller can
// hold the merged cases against a baseline again). The shards must be the N parts of one run
// (RunIdentity): throws InputError naming the file (from `files`, parallel to `parts`) that
// misses its run's identity, was written by another pipediff, drew another manifest's cases or
// judged them by other policies, is one of another number of shards or repeats one; a shard that
// is missing; a case that two shards both hold; a case count short of the run's.
SuiteResult merge_suite_results(const std::vector<SuiteResult>& parts,
                                const std::vector<std::string>& files = {});

}  // namespace pipediff
