// The suite's JSON: written from SuiteResult, read back with every key checked, and merged.
#include "suite/suite_json.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/json_input.h"

namespace pipediff {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 3> status_names = {"as_expected", "new_failure", "fixed"};
constexpr int outcome_count = 7;

json optional_count(const std::optional<std::size_t>& n) { return n ? json(*n) : json(nullptr); }

json figures_json(const CaseFigures& f) {
  return {{"width", f.width},
          {"height", f.height},
          {"max_abs", f.max_abs},
          {"mean_abs", f.mean_abs},
          {"pixels_differing", f.pixels_differing},
          {"pixels_over_tolerance", f.pixels_over_tolerance},
          {"fraction_over_tolerance", f.fraction_over_tolerance},
          {"coverage", optional_count(f.coverage)},
          {"visibility", optional_count(f.visibility)},
          {"shading", optional_count(f.shading)}};
}

json case_json(const CaseResult& c) {
  return {{"name", c.name},
          {"group", c.group},
          {"a", c.a},
          {"b", c.b},
          {"outcome", outcome_name(c.outcome)},
          {"seconds", c.seconds},
          {"message", c.message},
          {"figures", c.figures ? figures_json(*c.figures) : json(nullptr)},
          {"folder", c.folder},
          {"gl_version", c.gl_version}};
}

// Reading: each value is checked for its type, and a fault names the file and the key's path
// ("cases[3].figures.width"), so a hand-edited or truncated shard says where it went wrong.
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& where, const std::string& message) const {
    throw InputError(file_, 0, where.empty() ? message : where + ": " + message);
  }

  const json& member(const json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("no \"") + key + "\"");
    return *it;
  }

  std::string text(const json& object, const std::string& where, const char* key) const {
    const json& v = member(object, where, key);
    if (!v.is_string()) fail(path(where, key), "expected a string, got " + json_excerpt(v));
    return v.get<std::string>();
  }

  double number(const json& object, const std::string& where, const char* key) const {
    const json& v = member(object, where, key);
    if (!v.is_number()) fail(path(where, key), "expected a number, got " + json_excerpt(v));
    return v.get<double>();
  }

  int integer(const json& object, const std::string& where, const char* key) const {
    const json& v = member(object, where, key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 1 << 30)
      fail(path(where, key), "expected a whole number from 0 to 2^30, got " + json_excerpt(v));
    return v.get<int>();
  }

  std::size_t count(const json& v, const std::string& where) const {
    if (!v.is_number_unsigned())
      fail(where, "expected a count (0 or more), got " + json_excerpt(v));
    return v.get<std::size_t>();
  }

  std::optional<std::size_t> optional_count(const json& object, const std::string& where,
                                            const char* key) const {
    const json& v = member(object, where, key);
    if (v.is_null()) return std::nullopt;
    return count(v, path(where, key));
  }

  static std::string path(const std::string& where, const char* key) {
    return where.empty() ? key : where + "." + key;
  }

 private:
  std::string file_;
};

CaseFigures read_figures(const Reader& r, const json& j, const std::string& where) {
  if (!j.is_object()) r.fail(where, "expected an object or null, got " + json_excerpt(j));
  CaseFigures f;
  f.width = r.integer(j, where, "width");
  f.height = r.integer(j, where, "height");
  f.max_abs = r.integer(j, where, "max_abs");
  f.mean_abs = r.number(j, where, "mean_abs");
  f.pixels_differing =
      r.count(r.member(j, where, "pixels_differing"), Reader::path(where, "pixels_differing"));
  f.pixels_over_tolerance = r.count(r.member(j, where, "pixels_over_tolerance"),
                                    Reader::path(where, "pixels_over_tolerance"));
  f.fraction_over_tolerance = r.number(j, where, "fraction_over_tolerance");
  f.coverage = r.optional_count(j, where, "coverage");
  f.visibility = r.optional_count(j, where, "visibility");
  f.shading = r.optional_count(j, where, "shading");
  return f;
}

CaseResult read_case(const Reader& r, const json& j, const std::string& where) {
  if (!j.is_object()) r.fail(where, "expected an object, got " + json_excerpt(j));
  CaseResult c;
  c.name = r.text(j, where, "name");
  c.group = r.text(j, where, "group");
  c.a = r.text(j, where, "a");
  c.b = r.text(j, where, "b");
  try {
    c.outcome = parse_outcome(r.text(j, where, "outcome"));
  } catch (const InputError& e) {
    r.fail(Reader::path(where, "outcome"), e.what());
  }
  c.seconds = r.number(j, where, "seconds");
  c.message = r.text(j, where, "message");
  const json& figures = r.member(j, where, "figures");
  if (!figures.is_null()) c.figures = read_figures(r, figures, Reader::path(where, "figures"));
  c.folder = r.text(j, where, "folder");
  c.gl_version = r.text(j, where, "gl_version");
  return c;
}

BaselineStatus read_status(const Reader& r, const json& j, const std::string& where) {
  const std::string name = r.text(j, where, "baseline");
  for (std::size_t i = 0; i < status_names.size(); ++i) {
    if (name == status_names[i]) return BaselineStatus(i);
  }
  r.fail(Reader::path(where, "baseline"),
         "unknown status '" + name + "': use as_expected, new_failure or fixed");
}

// The written counts must be those of the cases: a shard cut short or edited by hand says so.
void check_counts(const Reader& r, const json& root, const SuiteResult& result) {
  if (!root.contains("counts")) return;
  const json& counts = root["counts"];
  if (!counts.is_object()) r.fail("counts", "expected an object, got " + json_excerpt(counts));
  std::array<std::size_t, outcome_count> have{};
  for (const CaseResult& c : result.cases) ++have[std::size_t(c.outcome)];
  for (int i = 0; i < outcome_count; ++i) {
    const std::string name(outcome_name(Outcome(i)));
    if (!counts.contains(name)) continue;
    const std::size_t said = r.count(counts[name], "counts." + name);
    if (said != have[i]) {
      r.fail("counts." + name,
             "says " + std::to_string(said) + ", the cases hold " + std::to_string(have[i]));
    }
  }
}

json run_json(const RunIdentity& run) {
  return {{"shard", std::to_string(run.shard) + "/" + std::to_string(run.shards)},
          {"cases_in_all", run.cases_in_all},
          {"cases_digest", run.cases_digest},
          {"policy_digest", run.policy_digest}};
}

RunIdentity read_run(const Reader& r, const json& j) {
  if (!j.is_object()) r.fail("run", "expected an object, got " + json_excerpt(j));
  RunIdentity run;
  const std::string shard = r.text(j, "run", "shard");
  const auto slash = shard.find('/');
  try {
    std::size_t used = 0;
    run.shard = std::stoi(shard, &used);
    run.shards = slash == std::string::npos ? 0 : std::stoi(shard.substr(slash + 1));
    if (used != slash) run.shards = 0;
  } catch (const std::exception&) {
    run.shards = 0;
  }
  if (run.shards < 1 || run.shard < 1 || run.shard > run.shards) {
    r.fail("run.shard", "expected K/N with 1 <= K <= N, got " + json_excerpt(j["shard"]));
  }
  run.cases_in_all = r.count(r.member(j, "run", "cases_in_all"), "run.cases_in_all");
  run.cases_digest = r.text(j, "run", "cases_digest");
  run.policy_digest = r.text(j, "run", "policy_digest");
  return run;
}

// A shard as a merge names it: its file and its K/N.
std::string shard_name(const std::string& file, const RunIdentity& run) {
  return file + " (shard " + std::to_string(run.shard) + "/" + std::to_string(run.shards) + ")";
}

// The shards must be the N parts of one run: one manifest's cases, one policy, one pipediff,
// every part there once.
void check_shards(const std::vector<SuiteResult>& parts, const std::vector<std::string>& files) {
  auto file = [&](std::size_t p) {
    return p < files.size() ? files[p] : "shard " + std::to_string(p + 1);
  };
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (!parts[p].run) {
      throw InputError(file(p), 0,
                       "says nothing of the run it is part of (no \"run\": written by an older "
                       "pipediff?); run that shard again");
    }
  }
  const RunIdentity& first = *parts[0].run;
  std::vector<std::string> holder(std::size_t(first.shards));
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const RunIdentity& run = *parts[p].run;
    const std::string name = shard_name(file(p), run), first_name = shard_name(file(0), first);
    if (parts[p].version != parts[0].version) {
      throw InputError(name + " was written by " + parts[p].version + ", " + first_name + " by " +
                       parts[0].version + ": run every shard with one pipediff");
    }
    if (run.cases_digest != first.cases_digest || run.cases_in_all != first.cases_in_all) {
      throw InputError(name + " drew other cases than " + first_name +
                       " (another manifest, or another --filter): merge the shards of one run");
    }
    if (run.policy_digest != first.policy_digest) {
      throw InputError(name + " judged its cases by other policies than " + first_name +
                       " (the manifest's policies changed between them): run them again");
    }
    if (run.shards != first.shards) {
      throw InputError(name + " is one of " + std::to_string(run.shards) + " shards, " +
                       first_name + " one of " + std::to_string(first.shards));
    }
    std::string& seen = holder[std::size_t(run.shard - 1)];
    if (!seen.empty()) throw InputError(seen + " and " + name + " are the same shard");
    seen = name;
  }
  for (std::size_t k = 0; k < holder.size(); ++k) {
    if (holder[k].empty()) {
      throw InputError("shard " + std::to_string(k + 1) + "/" + std::to_string(holder.size()) +
                       " is missing: give the JSON results of all " +
                       std::to_string(holder.size()) + " shards");
    }
  }
}

}  // namespace

std::string suite_json(const SuiteResult& result) {
  json counts = json::object();
  for (int i = 0; i < outcome_count; ++i) counts[std::string(outcome_name(Outcome(i)))] = 0;
  json cases = json::array();
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    const CaseResult& c = result.cases[i];
    counts[std::string(outcome_name(c.outcome))] =
        counts[std::string(outcome_name(c.outcome))].get<std::size_t>() + 1;
    json j = case_json(c);
    if (i < result.baseline.size()) j["baseline"] = status_names[std::size_t(result.baseline[i])];
    cases.push_back(std::move(j));
  }
  json root = {{"version", result.version},
               {"manifest", result.manifest},
               {"seconds", result.seconds},
               {"counts", counts},
               {"cases", cases}};
  if (result.run) root["run"] = run_json(*result.run);
  if (!result.baseline.empty()) {
    json by_status = {{"as_expected", 0}, {"new_failure", 0}, {"fixed", 0}};
    for (BaselineStatus s : result.baseline) {
      const char* name = status_names[std::size_t(s)];
      by_status[name] = by_status[name].get<std::size_t>() + 1;
    }
    root["baseline_counts"] = by_status;
  }
  return root.dump(2, ' ', false, json::error_handler_t::replace);
}

SuiteResult parse_suite_json(const std::string& text, const std::string& file) {
  const Reader r(file);
  const json root = parse_json(text, file);
  if (!root.is_object() || !root.contains("cases")) {
    throw InputError(file, 0, "not a suite's JSON results (suite --json): no \"cases\"");
  }
  SuiteResult result;
  result.version = r.text(root, "", "version");
  result.manifest = r.text(root, "", "manifest");
  result.seconds = r.number(root, "", "seconds");
  if (root.contains("run")) result.run = read_run(r, root["run"]);
  const json& cases = root["cases"];
  if (!cases.is_array()) r.fail("cases", "expected an array, got " + json_excerpt(cases));
  std::size_t with_status = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string where = "cases[" + std::to_string(i) + "]";
    result.cases.push_back(read_case(r, cases[i], where));
    if (cases[i].contains("baseline")) {
      result.baseline.push_back(read_status(r, cases[i], where));
      ++with_status;
    }
  }
  // Statuses run parallel to the cases: all or none.
  if (with_status != 0 && with_status != cases.size()) {
    r.fail("cases", std::to_string(with_status) + " of " + std::to_string(cases.size()) +
                        " cases have a baseline status: all or none must");
  }
  check_counts(r, root, result);
  return result;
}

std::string case_json_line(const CaseResult& result) {
  return case_json(result).dump(-1, ' ', false, json::error_handler_t::replace);
}

CaseResult parse_case_json(const std::string& text, const std::string& file) {
  const json j = parse_json(text, file);
  return read_case(Reader(file), j, "case");
}

SuiteResult merge_suite_results(const std::vector<SuiteResult>& parts,
                                const std::vector<std::string>& files) {
  if (parts.empty()) throw InputError("--merge: name the JSON results of each shard");
  check_shards(parts, files);
  SuiteResult merged;
  merged.manifest = parts[0].manifest;
  merged.version = parts[0].version;
  merged.run = RunIdentity{1, 1, parts[0].run->cases_in_all, parts[0].run->cases_digest,
                           parts[0].run->policy_digest};
  std::map<std::string, std::size_t> shard_of;  // case name -> the shard (from 1) holding it
  bool statuses = true;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const SuiteResult& part = parts[p];
    merged.seconds = std::max(merged.seconds, part.seconds);
    for (const CaseResult& c : part.cases) {
      const auto [at, fresh] = shard_of.emplace(c.name, p + 1);
      if (!fresh) {
        throw InputError("case '" + c.name + "' is in shard " + std::to_string(at->second) +
                         " and shard " + std::to_string(p + 1) +
                         ": merge the results of distinct shards");
      }
      merged.cases.push_back(c);
    }
    if (!part.cases.empty() && part.baseline.size() != part.cases.size()) statuses = false;
  }
  if (merged.cases.size() != merged.run->cases_in_all) {
    throw InputError("the shards hold " + std::to_string(merged.cases.size()) +
                     " cases, their run " + std::to_string(merged.run->cases_in_all) +
                     ": a shard was cut short or edited; run it again");
  }
  if (statuses) {
    for (const SuiteResult& part : parts) {
      merged.baseline.insert(merged.baseline.end(), part.baseline.begin(), part.baseline.end());
    }
  }
  return merged;
}

}  // namespace pipediff
