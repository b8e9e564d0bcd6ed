// The suite's HTML summary: one page, its table filtered in the browser.
#include "suite/html_report.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <set>
#include <vector>

#include "base/error.h"
#include "compare/html_text.h"
#include "suite/case_folder.h"

namespace pipediff {
namespace {

namespace fs = std::filesystem;

constexpr int outcome_count = 7;
// Per outcome, in Outcome's order: green, red, grey, amber, purple, magenta, orange.
constexpr std::array<const char*, outcome_count> colours = {
    "#2e7d32", "#c62828", "#616161", "#b8860b", "#6a1b9a", "#ad1457", "#e65100"};

// Text from the cases (messages, paths, GL strings) made one printable line, then escaped.
std::string html(std::string_view text) { return escape_html(printable(text)); }

// A path as the path of a relative URL: bytes other than unreserved ones and '/' are %-encoded,
// so a folder named "a#1" or "50% off" still links.
std::string url_path(const std::string& path) {
  static const char hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    if (plain) {
      out += char(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// `target` as seen from the folder `from`: the page's links work wherever the two folders are,
// as long as they keep their places relative to each other.
std::string link_from(const fs::path& target, const std::string& from) {
  std::error_code ec;
  fs::path link = fs::relative(fs::absolute(target), fs::absolute(from.empty() ? "." : from), ec);
  if (ec || link.empty()) link = fs::absolute(target);
  return url_path(link.generic_string());
}

std::string badge(Outcome outcome) {
  const std::string name(outcome_name(outcome));
  return "<span class=\"badge\" style=\"background:" + std::string(colours[int(outcome)]) + "\">" +
         name + "</span>";
}

const char* status_key(BaselineStatus status) {
  switch (status) {
    case BaselineStatus::new_failure: return "new_failure";
    case BaselineStatus::fixed: return "fixed";
    case BaselineStatus::as_expected: break;
  }
  return "as_expected";
}

// The picture cell: the composite as a thumbnail that opens, clicked, over the page at its own
// size (no larger than the window), where its words can be read; the case's report.html linked
// under it.
std::string picture_cell(const CaseResult& c, const std::string& out_dir,
                         const std::string& html_dir) {
  if (c.folder.empty()) return "";
  const fs::path folder = fs::path(out_dir.empty() ? "." : out_dir) / c.folder;
  // A case that could not compare (a command that failed) keeps what it printed, not a picture.
  const CaseFolderContents contents = case_folder_contents(folder);
  if (!contents.composite) {
    std::string links;
    for (const std::string& log : contents.command_logs) {
      links += (links.empty() ? "" : "<br>") + std::string("<a href=\"") +
               escape_html(link_from(folder / log, html_dir)) + "\">" + log + "</a>";
    }
    return links;
  }
  std::string picture;
  try {
    picture =
        "<details class=\"picture\"><summary title=\"full size\"><img class=\"thumb\" alt=\"" +
        html(c.name) + ": A, B, difference\" src=\"" +
        png_data_uri((folder / "composite.png").string()) + "\"></summary></details>";
  } catch (const InputError& e) {
    picture = "<small>" + html(e.what()) + "</small><br>";
  }
  return picture + "<a href=\"" + escape_html(link_from(folder / "report.html", html_dir)) +
         "\">report.html</a>";
}

std::string case_row(const SuiteResult& result, std::size_t i, const std::string& out_dir,
                     const std::string& html_dir) {
  const CaseResult& c = result.cases[i];
  const bool has_status = i < result.baseline.size();
  const BaselineStatus status = has_status ? result.baseline[i] : BaselineStatus::as_expected;
  std::string mark;
  if (status == BaselineStatus::new_failure) mark = " <span class=\"mark new\">new failure</span>";
  if (status == BaselineStatus::fixed) mark = " <span class=\"mark fixed\">fixed</span>";
  if (has_status && status == BaselineStatus::as_expected && is_failure(c.outcome))
    mark = " <span class=\"mark known\">known</span>";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", c.seconds);
  return "<tr data-outcome=\"" + std::string(outcome_name(c.outcome)) + "\" data-failing=\"" +
         (is_failure(c.outcome) ? "1" : "0") + "\" data-group=\"" + html(c.group) +
         "\" data-baseline=\"" + status_key(status) + "\"><td title=\"" +
         html("A: " + c.a + "; B: " + c.b) + "\">" + html(c.name) + "</td><td>" + html(c.group) +
         "</td><td>" + badge(c.outcome) + mark + "</td><td class=\"num\">" + seconds + "</td><td>" +
         html(c.message) + "</td><td>" + picture_cell(c, out_dir, html_dir) + "</td></tr>\n";
}

const char* style =
    "body{font-family:sans-serif;background:#18181c;color:#eee;margin:2em}\n"
    "table{border-collapse:collapse;width:100%}th,td{padding:.3em .8em;text-align:left;"
    "vertical-align:top;border-bottom:1px solid #333}th{white-space:nowrap}"
    "td.num{text-align:right}\n"
    ".badge{display:inline-block;padding:.15em .6em;border-radius:.8em;color:#fff;"
    "font-weight:bold}\n"
    ".counts .badge{margin-right:.5em;cursor:pointer}.counts .none{opacity:.35}\n"
    ".mark{font-size:.8em;padding:.1em .4em;border:1px solid;border-radius:.3em}\n"
    ".mark.new{color:#ff8a80}.mark.fixed{color:#b9f6ca}.mark.known{color:#aaa}\n"
    "img.thumb{border:1px solid #444;width:320px;cursor:zoom-in}a{color:#8ab4f8}\n"
    "details.picture summary{list-style:none}"
    "details.picture summary::-webkit-details-marker{display:none}\n"
    // Opened, the composite lies over the page at its own size, no larger than the window.
    "details.picture[open] img.thumb{position:fixed;inset:0;margin:auto;width:auto;"
    "max-width:calc(100vw - 2em);max-height:calc(100vh - 2em);z-index:1;"
    "image-rendering:pixelated;box-shadow:0 0 0 100vmax rgba(0,0,0,.75);cursor:zoom-out}\n"
    "select{margin-right:1.5em}\n";

// Shows the rows that every select allows; a count's badge picks its outcome. The selection is
// kept in the address (#outcome=Fail&group=ray), so a filtered view can be linked to.
const char* script =
    "const rows = Array.from(document.querySelectorAll('#cases tbody tr'));\n"
    "const selects = Array.from(document.querySelectorAll('select'));\n"
    "const pick = id => document.getElementById(id) ? document.getElementById(id).value : '';\n"
    "function filter() {\n"
    "  const outcome = pick('outcome'), group = pick('group'), baseline = pick('baseline');\n"
    "  let shown = 0;\n"
    "  for (const row of rows) {\n"
    "    const ok = (!outcome || row.dataset.outcome === outcome ||\n"
    "                (outcome === 'failing' && row.dataset.failing === '1')) &&\n"
    "               (!group || row.dataset.group === group) &&\n"
    "               (!baseline || row.dataset.baseline === baseline);\n"
    "    row.hidden = !ok;\n"
    "    shown += ok;\n"
    "  }\n"
    "  document.getElementById('shown').textContent = shown + ' of ' + rows.length + ' cases';\n"
    "  const kept = new URLSearchParams();\n"
    "  for (const select of selects) if (select.value) kept.set(select.id, select.value);\n"
    "  history.replaceState(null, '', kept.toString() ? '#' + kept : location.pathname);\n"
    "}\n"
    "const asked = new URLSearchParams(location.hash.slice(1));\n"
    "for (const select of selects) {\n"
    "  if (asked.has(select.id)) select.value = asked.get(select.id);\n"
    "  select.onchange = filter;\n"
    "}\n"
    "for (const count of document.querySelectorAll('.counts .badge:not(.none)')) {\n"
    "  count.onclick = () => { document.getElementById('outcome').value = "
    "count.dataset.outcome; filter(); };\n"
    "}\n"
    "filter();\n";

}  // namespace

std::string suite_html(const SuiteResult& result, const std::string& out_dir,
                       const std::string& html_dir) {
  std::array<std::size_t, outcome_count> counts{};
  std::vector<std::string> groups;
  std::set<std::string> seen;
  std::size_t new_failures = 0, fixed = 0;
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    const CaseResult& c = result.cases[i];
    ++counts[int(c.outcome)];
    if (seen.insert(c.group).second) groups.push_back(c.group);
    if (i < result.baseline.size()) {
      new_failures += result.baseline[i] == BaselineStatus::new_failure;
      fixed += result.baseline[i] == BaselineStatus::fixed;
    }
  }

  std::string count_badges, outcome_options;
  for (int i = 0; i < outcome_count; ++i) {
    const std::string name(outcome_name(Outcome(i)));
    count_badges += "<span class=\"badge" + std::string(counts[i] ? "" : " none") +
                    "\" data-outcome=\"" + name + "\" style=\"background:" + colours[i] + "\">" +
                    name + " " + std::to_string(counts[i]) + "</span>";
    if (counts[i]) outcome_options += "<option value=\"" + name + "\">" + name + "</option>";
  }
  std::string group_options;
  for (const std::string& group : groups) {
    group_options += "<option value=\"" + html(group) + "\">" + html(group) + "</option>";
  }
  std::string summary = std::to_string(result.cases.size()) + " cases";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, " in %.1f s", result.seconds);
  summary += seconds;
  std::string baseline_select;
  if (!result.baseline.empty()) {
    summary += "; against the baseline: " + std::to_string(new_failures) + " new failures, " +
               std::to_string(fixed) + " fixed";
    baseline_select =
        "<label>baseline <select id=\"baseline\"><option value=\"\">all</option>"
        "<option value=\"new_failure\">new failures</option>"
        "<option value=\"fixed\">fixed</option></select></label>";
  }
  std::string rows;
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    rows += case_row(result, i, out_dir, html_dir);
  }
  const std::string title = "pipediff suite: " + html(result.manifest);
  return "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + title +
         "</title>\n<style>\n" + style + "</style></head><body>\n<h1>" + title + "</h1>\n<p>" +
         html(result.version) + ": " + summary + "</p>\n<p class=\"counts\">" + count_badges +
         "</p>\n<p><label>outcome <select id=\"outcome\"><option value=\"\">all</option>"
         "<option value=\"failing\">failing (Fail, InternalError, Timeout)</option>" +
         outcome_options +
         "</select></label><label>group <select id=\"group\">"
         "<option value=\"\">all</option>" +
         group_options + "</select></label>" + baseline_select +
         "<span id=\"shown\"></span></p>\n<table id=\"cases\"><thead><tr><th>case</th>"
         "<th>group</th><th>outcome</th><th>time (s)</th><th>message</th><th>picture</th></tr>"
         "</thead><tbody>\n" +
         rows + "</tbody></table>\n<script>\n" + script + "</script>\n</body></html>\n";
}

}  // namespace pipediff
