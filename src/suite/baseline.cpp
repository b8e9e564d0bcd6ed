// Reading a baseline and holding results against it (baseline.h).
#include "suite/baseline.h"

#include <sstream>

#include "base/error.h"
#include "base/input_file.h"
#include "base/output_file.h"

namespace pipediff {

std::map<std::string, Outcome> load_baseline(const std::string& path) {
  std::map<std::string, Outcome> expected;
  std::istringstream text(read_input_file(path, "a baseline"));
  std::string line;
  for (int number = 1; std::getline(text, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    while (!line.empty() && std::isspace((unsigned char)line.back())) line.pop_back();
    if (line.empty()) continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos) {
      throw InputError(path, number, "is not `case name,Outcome` (for example cornell.a.b,Fail)");
    }
    try {
      expected[line.substr(0, comma)] = parse_outcome(line.substr(comma + 1));
    } catch (const InputError& e) {
      throw InputError(path, number, e.what());
    }
  }
  return expected;
}

std::vector<BaselineStatus> against_baseline(const std::vector<CaseResult>& cases,
                                             const std::map<std::string, Outcome>& baseline) {
  std::vector<BaselineStatus> status;
  for (const CaseResult& c : cases) {
    const auto listed = baseline.find(c.name);
    const bool expected_to_fail = listed != baseline.end() && is_failure(listed->second);
    if (!is_failure(c.outcome)) {
      status.push_back(expected_to_fail ? BaselineStatus::fixed : BaselineStatus::as_expected);
    } else {
      status.push_back(listed != baseline.end() && listed->second == c.outcome
                           ? BaselineStatus::as_expected
                           : BaselineStatus::new_failure);
    }
  }
  return status;
}

std::string baseline_text(const std::vector<CaseResult>& cases) {
  std::string text;
  for (const CaseResult& c : cases) {
    if (is_failure(c.outcome)) text += c.name + "," + std::string(outcome_name(c.outcome)) + "\n";
  }
  return text;
}

}  // namespace pipediff
