// JUnit XML: the cases by group, each outcome as the schema Jenkins and GitLab read has it.
#include "suite/junit_report.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "base/error.h"
#include "compare/html_text.h"
#include "suite/case_folder.h"

namespace pipediff {
namespace {

// One line of text, safe in XML 1.0 content and in a double-quoted attribute. printable() writes
// control characters and bytes that are not UTF-8 as \xHH; U+FFFE and U+FFFF, which XML does not
// allow either, go the same way; escape_html does the markup.
std::string xml_text(std::string_view text) {
  std::string line = printable(text);
  for (const char* bad : {"\xEF\xBF\xBE", "\xEF\xBF\xBF"}) {
    const std::string escaped = bad[2] == '\xBE' ? "\\xEF\\xBF\\xBE" : "\\xEF\\xBF\\xBF";
    for (std::size_t at = line.find(bad); at != std::string::npos; at = line.find(bad, at))
      line.replace(at, 3, escaped);
  }
  return escape_html(line);
}

// Lines of content, each made safe on its own, joined by newlines.
std::string xml_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) {
    if (!out.empty()) out += '\n';
    out += xml_text(line);
  }
  return out;
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

std::string figures_line(const CaseFigures& f) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%dx%d: max_abs %d, mean_abs %.4f, %zu pixels differ, %zu over tolerance (%.4f%%)",
                f.width, f.height, f.max_abs, f.mean_abs, f.pixels_differing,
                f.pixels_over_tolerance, 100.0 * f.fraction_over_tolerance);
  std::string text = line;
  if (f.coverage && f.visibility && f.shading) {
    text += "; causes: coverage " + std::to_string(*f.coverage) + ", visibility " +
            std::to_string(*f.visibility) + ", shading " + std::to_string(*f.shading);
  }
  return text;
}

// What a failure's or an error's body says beyond its message: both sides and the figures.
std::vector<std::string> details(const CaseResult& c) {
  std::vector<std::string> lines = {c.message, "A: " + c.a, "B: " + c.b};
  if (!c.gl_version.empty()) lines.push_back("GL: " + c.gl_version);
  if (c.figures) lines.push_back(figures_line(*c.figures));
  return lines;
}

std::string baseline_line(BaselineStatus status, Outcome outcome) {
  switch (status) {
    case BaselineStatus::new_failure: return "Baseline: a new failure";
    case BaselineStatus::fixed: return "Baseline: fixed (listed as failing, now passes)";
    case BaselineStatus::as_expected:
      return is_failure(outcome) ? "Baseline: a known failure (listed in the baseline)" : "";
  }
  return "";
}

// A failure the baseline expects: reported as skipped, as deqp-runner reports only the
// failures a run did not expect, so that the CI page is red only for those.
bool known_failure(const SuiteResult& result, std::size_t index) {
  return index < result.baseline.size() && result.baseline[index] == BaselineStatus::as_expected &&
         is_failure(result.cases[index].outcome);
}

struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double seconds = 0.0;

  void add(const CaseResult& c, bool known) {
    ++tests;
    failures += !known && c.outcome == Outcome::fail;
    errors += !known && (c.outcome == Outcome::internal_error || c.outcome == Outcome::timeout);
    skipped += known || c.outcome == Outcome::not_supported;
    seconds += c.seconds;
  }
  std::string attributes() const {
    return "tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) +
           "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" + std::to_string(skipped) +
           "\"";
  }
};

std::string testcase(const SuiteResult& result, std::size_t index, const std::string& out_dir) {
  const CaseResult& c = result.cases[index];
  const std::string prefix = c.group + ".";
  const std::string name =
      c.name.compare(0, prefix.size(), prefix) == 0 ? c.name.substr(prefix.size()) : c.name;
  std::string xml = "    <testcase classname=\"" + xml_text(c.group) + "\" name=\"" +
                    xml_text(name) + "\" time=\"" + seconds_text(c.seconds) + "\"";
  std::string body;
  const std::string type(outcome_name(c.outcome));
  switch (known_failure(result, index) ? Outcome::not_supported : c.outcome) {
    case Outcome::fail:
      body += "      <failure message=\"" + xml_text(c.message) + "\" type=\"" + type + "\">" +
              xml_lines(details(c)) + "</failure>\n";
      break;
    case Outcome::internal_error:
    case Outcome::timeout:
      body += "      <error message=\"" + xml_text(c.message) + "\" type=\"" + type + "\">" +
              xml_lines(details(c)) + "</error>\n";
      break;
    case Outcome::not_supported:
      body += "      <skipped message=\"" +
              xml_text(known_failure(result, index)
                           ? "known " + type + " (in the baseline): " + c.message
                           : c.message) +
              "\"/>\n";
      break;
    default: break;
  }
  std::vector<std::string> out;
  if (c.outcome == Outcome::quality_warning) out.push_back("QualityWarning: " + c.message);
  if (c.outcome == Outcome::flake) {
    out.push_back("Flake: failed then passed");
    if (!c.message.empty()) out.push_back(c.message);
  }
  if (index < result.baseline.size()) {
    const std::string line = baseline_line(result.baseline[index], c.outcome);
    if (!line.empty()) out.push_back(line);
  }
  if (!c.folder.empty()) {
    namespace fs = std::filesystem;
    const fs::path dir = out_dir.empty() ? fs::path(c.folder) : fs::path(out_dir) / c.folder;
    // The composite, unless the folder is there without one (a command that failed: its logs).
    const CaseFolderContents contents = case_folder_contents(dir);
    if (contents.composite)
      out.push_back("[[ATTACHMENT|" + (dir / "composite.png").string() + "]]");
    for (const std::string& log : contents.command_logs) {
      out.push_back("[[ATTACHMENT|" + (dir / log).string() + "]]");
    }
  }
  if (!out.empty()) body += "      <system-out>" + xml_lines(out) + "</system-out>\n";
  return xml + (body.empty() ? "/>\n" : ">\n" + body + "    </testcase>\n");
}

}  // namespace

std::string suite_junit_xml(const SuiteResult& result, const std::string& out_dir) {
  // Groups in the order their first case comes, each holding its cases in the manifest's order.
  std::vector<std::string> groups;
  std::map<std::string, std::vector<std::size_t>> members;
  Counts all;
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    const std::string& group = result.cases[i].group;
    if (!members.count(group)) groups.push_back(group);
    members[group].push_back(i);
    all.add(result.cases[i], known_failure(result, i));
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" +
                    xml_text(result.manifest.empty() ? "pipediff suite" : result.manifest) + "\" " +
                    all.attributes() + " time=\"" + seconds_text(result.seconds) + "\">\n";
  for (const std::string& group : groups) {
    Counts counts;
    std::string cases;
    for (std::size_t i : members[group]) {
      counts.add(result.cases[i], known_failure(result, i));
      cases += testcase(result, i, out_dir);
    }
    xml += "  <testsuite name=\"" + xml_text(group) + "\" " + counts.attributes() + " time=\"" +
           seconds_text(counts.seconds) + "\">\n" + cases + "  </testsuite>\n";
  }
  return xml + "</testsuites>\n";
}

}  // namespace pipediff
