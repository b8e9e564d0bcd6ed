// Running suite cases in worker processes, as deqp-runner runs the CTS: each worker is a
// `pipediff suite --worker` process that keeps its renderers from case to case; a case that
// crashes its worker or runs past its time limit fails alone (InternalError, Timeout), and a
// fresh worker takes the next case. A case that fails is run once more: if it passes then, it
// is a Flake.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "suite/manifest.h"
#include "suite/suite_result.h"

namespace pipediff {

struct PoolOptions {
  std::string program;          // the pipediff binary the workers run
  std::string manifest_folder;  // where the cases' commands run
  std::string out;              // the run's folder
  int jobs = 1;                 // worker processes
  int threads = 1;              // each worker's renderers' threads (registry.h)
  double timeout = 0.0;         // > 0: every case's limit in seconds, instead of its own
  bool rerun_failures = true;
  // After each case's final outcome: the result, cases finished, cases in all.
  std::function<void(const CaseResult&, std::size_t, std::size_t)> finished;
  // While cases are in hand, about twice a second: a live progress line keeps its clock going.
  std::function<void()> waiting;
};

// Runs cases[chosen[i]] for every i; the results come back in the order of `chosen`.
std::vector<CaseResult> run_in_workers(const std::vector<SuiteCase>& cases,
                                       const std::vector<std::size_t>& chosen,
                                       const PoolOptions& options);

// The worker's side (`pipediff suite --worker FILE --out DIR`): reads the cases written by
// run_in_workers from FILE, then case indices from stdin, one a line, and answers each with its
// result, one JSON line on file descriptor 3; its renderers draw on `threads` threads. Returns the
// process's exit code.
int worker_main(const std::string& cases_file, const std::string& out, int threads);

}  // namespace pipediff
