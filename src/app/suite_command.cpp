// pipediff suite MANIFEST: conformance cases from a manifest, run in worker processes, held
// against a baseline, reported as JUnit XML, JSON and HTML. Exit 0 when no case fails that the
// baseline does not expect, 1 when one does, 2 on an error (a bad manifest, an unwritable output).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "base/error.h"
#include "base/input_file.h"
#include "base/output_file.h"
#include "base/version.h"
#include "base/warnings.h"
#include "commands.h"
#include "suite/baseline.h"
#include "suite/child_processes.h"
#include "suite/ending_signals.h"
#include "suite/html_report.h"
#include "suite/junit_report.h"
#include "suite/manifest.h"
#include "suite/suite_folder.h"
#include "suite/suite_json.h"
#include "suite/worker_pool.h"

namespace pipediff {
namespace {

struct SuiteOptions {
  std::vector<std::string> inputs;  // the manifest, or with --merge the JSON results
  std::vector<std::string> filters;
  int jobs = 0;
  int threads = 0;
  std::string out = "suite-out";
  std::string junit, json, html, baseline, shard, worker;
  double timeout = 0.0;
  bool update_goldens = false, merge = false, list = false, no_rerun = false, wait = false;
};

std::string clock_time(double seconds) {
  const long s = long(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

// On a terminal, one line redrawn in place; otherwise a line per case that did not pass.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), live_(isatty(2) && !quiet()) {}

  void finished(const CaseResult& r, std::size_t done) {
    if (is_failure(r.outcome)) ++failing_;
    done_ = done;
    if (live_) std::fprintf(stderr, "\r\033[K");
    if (r.outcome != Outcome::pass) {
      std::fprintf(stderr, "%-14s %s: %s\n", std::string(outcome_name(r.outcome)).c_str(),
                   r.name.c_str(), r.message.c_str());
    }
    draw();
  }

  // Between results: the line's clock moves on.
  void tick() {
    if (live_ && done_ < total_) draw();
  }

  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  void draw() {
    if (live_) {
      const double elapsed = seconds();
      const std::string eta =
          done_ ? clock_time(elapsed / double(done_) * double(total_ - done_)) : "-";
      std::fprintf(stderr, "\r\033[Ksuite: %zu/%zu cases, %zu failing, %s elapsed, ETA %s", done_,
                   total_, failing_, clock_time(elapsed).c_str(), eta.c_str());
      if (done_ == total_) std::fprintf(stderr, "\r\033[K");
    }
    std::fflush(stderr);
  }

  std::size_t total_, done_ = 0, failing_ = 0;
  bool live_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// --update-goldens: a failing case against a golden gets the image its other side drew.
// Returns the names of the cases whose goldens it wrote.
std::vector<std::string> update_goldens(const std::vector<SuiteCase>& cases,
                                        const std::vector<std::size_t>& chosen,
                                        const std::vector<CaseResult>& results,
                                        const std::string& out) {
  std::vector<std::string> updated;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const SuiteCase& c = cases[chosen[i]];
    const CaseResult& r = results[i];
    const bool a_golden = c.a.kind == SuiteSide::Kind::golden;
    const bool b_golden = c.b.kind == SuiteSide::Kind::golden;
    if (r.outcome != Outcome::fail || a_golden == b_golden || r.folder.empty()) continue;
    const std::string drawn = out + "/" + r.folder + (a_golden ? "/b.png" : "/a.png");
    if (!std::filesystem::exists(drawn)) continue;
    const std::string& golden = a_golden ? c.a.golden : c.b.golden;
    const bool existed = std::filesystem::exists(golden);
    const std::filesystem::path parent = std::filesystem::path(golden).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    write_output_file(golden, read_input_file(drawn, "an image"));
    std::printf("updated %s: %s\n", golden.c_str(),
                existed ? r.message.c_str() : "it did not exist");
    updated.push_back(r.name);
  }
  return updated;
}

// Every report path checked before the manifest is read and before any case: the folders it
// goes in made, a file tried in each (output_file.h).
void check_report_paths(const SuiteOptions& o) {
  for (const auto& [file, option] : {std::pair{o.junit, "--junit"}, std::pair{o.json, "--json"}}) {
    if (!file.empty()) check_output_path(file, option);
  }
  if (!o.html.empty()) check_output_path(o.html + "/index.html", "--html");
}

// A stale report must not pass for this run's: the reports go as it starts and come at its end.
void remove_earlier_reports(const SuiteOptions& o) {
  for (const std::string& file : {o.junit, o.json}) remove_earlier_output(file);
  if (!o.html.empty()) remove_earlier_output(o.html + "/index.html");
}

void write_reports(const SuiteOptions& o, const SuiteResult& result) {
  if (!o.json.empty()) write_output_file(o.json, suite_json(result) + "\n");
  if (!o.junit.empty()) write_output_file(o.junit, suite_junit_xml(result, o.out));
  if (!o.html.empty()) write_output_file(o.html + "/index.html", suite_html(result, o.out, o.html));
}

// The closing lines: counts by outcome, the new failures, the fixed ones, where the reports are.
int summarise(const SuiteOptions& o, const SuiteResult& result,
              const std::vector<std::string>& updated) {
  // A report on standard output keeps it to itself: the summary goes to standard error.
  FILE* out = is_standard_output(o.junit) || is_standard_output(o.json) ? stderr : stdout;
  std::size_t counts[7] = {};
  for (const CaseResult& c : result.cases) ++counts[int(c.outcome)];
  std::string line;
  for (int i = 0; i < 7; ++i) {
    if (counts[i] == 0) continue;
    line += (line.empty() ? "" : ", ") + std::to_string(counts[i]) + " " +
            std::string(outcome_name(Outcome(i)));
  }
  std::fprintf(out, "suite: %zu cases in %s: %s\n", result.cases.size(),
               clock_time(result.seconds).c_str(), line.c_str());
  std::size_t new_failures = 0;
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    const CaseResult& c = result.cases[i];
    const BaselineStatus status =
        result.baseline.empty()
            ? (is_failure(c.outcome) ? BaselineStatus::new_failure : BaselineStatus::as_expected)
            : result.baseline[i];
    if (std::find(updated.begin(), updated.end(), c.name) != updated.end()) continue;
    if (status == BaselineStatus::new_failure) {
      ++new_failures;
      std::fprintf(out, "new failure: %s (%s): %s\n", c.name.c_str(),
                   std::string(outcome_name(c.outcome)).c_str(), c.message.c_str());
    } else if (status == BaselineStatus::fixed) {
      std::fprintf(out, "fixed: %s now gives %s: take its line out of the baseline\n",
                   c.name.c_str(), std::string(outcome_name(c.outcome)).c_str());
    } else if (is_failure(c.outcome)) {
      std::fprintf(out, "known failure: %s (%s, in the baseline)\n", c.name.c_str(),
                   std::string(outcome_name(c.outcome)).c_str());
    }
  }
  for (const auto& [file, what] : {std::pair{o.junit, "JUnit"}, std::pair{o.json, "JSON"}}) {
    if (!file.empty() && !quiet() && !is_standard_output(file))
      std::fprintf(out, "wrote %s (%s)\n", file.c_str(), what);
  }
  if (!o.html.empty() && !quiet())
    std::fprintf(out, "wrote %s/index.html (HTML summary)\n", o.html.c_str());
  std::fprintf(out, "result: %s\n", new_failures ? "new failures (exit 1)" : "pass");
  return new_failures ? 1 : 0;
}

int run_merge(const SuiteOptions& o) {
  if (o.inputs.empty()) throw InputError("--merge: name the JSON results of each shard");
  check_report_paths(o);
  std::vector<SuiteResult> parts;
  for (const std::string& file : o.inputs) {
    parts.push_back(parse_suite_json(read_input_file(file, "a suite's JSON results"), file));
  }
  SuiteResult merged = merge_suite_results(parts, o.inputs);
  if (!o.baseline.empty())
    merged.baseline = against_baseline(merged.cases, load_baseline(o.baseline));
  write_reports(o, merged);
  return summarise(o, merged, {});
}

// Where the models a manifest's random groups generate are written.
std::string generated_folder(const SuiteOptions& o) { return o.out + "/generated"; }

// The manifest's cases that --filter and --shard choose, as indices, and the identity of the
// run they make.
std::vector<std::size_t> choose_cases(const SuiteOptions& o, const Manifest& manifest,
                                      RunIdentity& run) {
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < manifest.cases.size(); ++i) {
    const std::string& name = manifest.cases[i].name;
    if (o.filters.empty() || std::any_of(o.filters.begin(), o.filters.end(),
                                         [&](auto& glob) { return matches_filter(name, glob); })) {
      chosen.push_back(i);
    }
  }
  if (chosen.empty()) throw InputError(o.inputs[0], 0, "no case matches --filter");
  const CaseDigests digests =
      digest_cases(manifest.cases, chosen, {manifest.folder, generated_folder(o)});
  run.cases_in_all = chosen.size();
  run.cases_digest = digests.cases;
  run.policy_digest = digests.policies;
  if (o.shard.empty()) return chosen;
  std::vector<std::size_t> sharded;
  for (std::size_t k : shard_cases(chosen.size(), o.shard)) sharded.push_back(chosen[k]);
  std::sscanf(o.shard.c_str(), "%d/%d", &run.shard, &run.shards);
  return sharded;
}

int run_suite(const SuiteOptions& o) {
  if (o.inputs.size() != 1) throw InputError("suite: name one manifest (or use --merge)");
  check_report_paths(o);
  if (o.list) {
    const Manifest manifest = load_manifest(o.inputs[0], generated_folder(o));
    RunIdentity run;
    for (std::size_t i : choose_cases(o, manifest, run))
      std::printf("%s\n", manifest.cases[i].name.c_str());
    return 0;
  }
  // From here an ending signal (TERM, INT, HUP) ends the run through RunEnded: the workers and
  // everything they started are ended, the staging folders removed (SuiteFolder), no report
  // written.
  const SuiteFolder folder(o.out, {o.junit, o.json, o.html}, o.wait);
  remove_earlier_reports(o);
  const Manifest manifest = load_manifest(o.inputs[0], generated_folder(o));
  SuiteResult result;
  result.manifest = o.inputs[0];
  result.version = pipediff_version;
  result.run.emplace();
  const std::vector<std::size_t> chosen = choose_cases(o, manifest, *result.run);
  const std::map<std::string, Outcome> baseline =
      o.baseline.empty() ? std::map<std::string, Outcome>{} : load_baseline(o.baseline);
  if (chosen.empty()) {
    // More shards than cases: this one holds none, and its (empty) results still merge.
    note("shard " + o.shard + " holds none of the " + std::to_string(result.run->cases_in_all) +
         " cases");
    write_reports(o, result);
    return summarise(o, result, {});
  }

  for (std::size_t i : chosen) {
    std::filesystem::remove_all(o.out + "/cases/" + manifest.cases[i].name);
  }
  Progress progress(chosen.size());
  PoolOptions pool;
  pool.program = std::filesystem::read_symlink("/proc/self/exe").string();
  pool.manifest_folder = std::filesystem::absolute(manifest.folder).string();
  pool.out = o.out;
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  pool.jobs = o.jobs > 0 ? o.jobs : cores;
  // The cores shared among the workers unless --threads says otherwise.
  pool.threads = o.threads > 0 ? o.threads : std::max(1, cores / pool.jobs);
  pool.timeout = o.timeout;
  pool.rerun_failures = !o.no_rerun;
  pool.finished = [&](const CaseResult& r, std::size_t done, std::size_t) {
    progress.finished(r, done);
  };
  pool.waiting = [&] { progress.tick(); };

  result.cases = run_in_workers(manifest.cases, chosen, pool);
  result.seconds = progress.seconds();
  stop_if_ending();
  if (!o.baseline.empty()) result.baseline = against_baseline(result.cases, baseline);
  const std::vector<std::string> updated =
      o.update_goldens ? update_goldens(manifest.cases, chosen, result.cases, o.out)
                       : std::vector<std::string>{};
  write_reports(o, result);
  return summarise(o, result, updated);
}

// A run that a signal ended says so, and exits as a shell reports a process a signal ended.
int run_suite_to_its_end(const SuiteOptions& o) {
  const CatchEndingSignals signals;
  try {
    return run_suite(o);
  } catch (const RunEnded& ended) {
    if (isatty(2)) std::fprintf(stderr, "\r\033[K");  // the progress line
    std::fprintf(stderr,
                 "pipediff: suite: ended by %s before its cases finished; its workers and "
                 "their commands were ended, no reports written\n",
                 signal_name(ended.signal));
    return 128 + ended.signal;
  }
}

}  // namespace

Command add_suite_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "suite",
      "Run a manifest's conformance cases in worker processes; exit 1 on a failure the "
      "baseline does not expect");
  auto o = std::make_shared<SuiteOptions>();
  command
      ->add_option("MANIFEST", o->inputs,
                   "the manifest (JSON; docs/suite.md), or with --merge the JSON results "
                   "of each shard")
      ->type_name("FILE");
  command->add_option("--filter", o->filters, "only the cases whose name matches GLOB (repeatable)")
      ->type_name("GLOB");
  command->add_option("-j,--jobs", o->jobs, "worker processes (default: the machine's cores)")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  command->add_option("--out", o->out, "folder for the cases that do not pass (cases/NAME/)")
      ->type_name("DIR")
      ->capture_default_str();
  command->add_option("--junit", o->junit, "write JUnit XML to FILE")->type_name("FILE");
  command->add_option("--json", o->json, "write every case's outcome and figures as JSON to FILE")
      ->type_name("FILE");
  command->add_option("--html", o->html, "write an HTML summary into DIR (index.html)")
      ->type_name("DIR");
  command
      ->add_option("--baseline", o->baseline,
                   "expected failures, `case name,Outcome` a line: only others fail the run")
      ->type_name("FILE");
  command->add_flag("--update-goldens", o->update_goldens,
                    "write the drawn image over each failing or missing golden, naming each");
  command->add_option("--shard", o->shard, "run only the K-th of N stable parts of the cases (K/N)")
      ->type_name("K/N");
  command->add_flag("--merge", o->merge, "join the JSON results of shards into one set of reports");
  command
      ->add_option("--timeout", o->timeout,
                   "each case's time limit in seconds (default: the manifest's)")
      ->type_name("SECONDS")
      ->check(CLI::Range(0.1, 86400.0));
  command
      ->add_option("--threads", o->threads,
                   "threads each worker draws on (default: the machine's cores over --jobs)")
      ->check(CLI::Range(1, 256));
  command->add_flag("--list", o->list, "print the names of the cases that would run, and stop");
  command->add_flag("--no-rerun", o->no_rerun, "do not run a failing case a second time");
  command->add_flag("--wait", o->wait,
                    "when another run holds --out, wait for it to end instead of refusing");
  command->add_option("--worker", o->worker)->group("");  // the worker processes' own entry

  return {command, [o]() {
            if (!o->worker.empty()) return worker_main(o->worker, o->out, std::max(1, o->threads));
            return o->merge ? run_merge(*o) : run_suite_to_its_end(*o);
          }};
}

}  // namespace pipediff
