// The suite's reports on a SuiteResult made by hand with one case of every outcome: the JSON
// round-trips exactly and refuses what is malformed, shards merge and refuse a case twice, the
// JUnit XML's counts hold (checked again by python3's ElementTree in tests/suite/check_junit.py),
// and the HTML page is self-contained and shows its pictures in headless Chromium
// (tests/suite/screenshot_html.sh).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/output_file.h"
#include "compare/diff_pictures.h"
#include "image/image.h"
#include "suite/html_report.h"
#include "suite/junit_report.h"
#include "suite/suite_json.h"
#include "temp_dir.h"

namespace pipediff {
namespace {

const std::string scripts = PIPEDIFF_SOURCE_DIR "/tests/suite";

CaseFigures figures(bool with_causes) {
  CaseFigures f;
  f.width = 96;
  f.height = 64;
  f.max_abs = 200;
  f.mean_abs = 1.0 / 3.0;  // no short decimal: the JSON must keep every bit
  f.pixels_differing = 1234;
  f.pixels_over_tolerance = 617;
  f.fraction_over_tolerance = 617.0 / (96 * 64);
  if (with_causes) {
    f.coverage = 1000;
    f.visibility = 0;
    f.shading = 234;
  }
  return f;
}

CaseResult make_case(const std::string& group, const std::string& name, Outcome outcome,
                     const std::string& message) {
  CaseResult c;
  c.group = group;
  c.name = group + "." + name;
  c.a = "cpu-raster (gl)";
  c.b = "gl-shader (gl)";
  c.outcome = outcome;
  c.seconds = 0.1 + 0.2;  // 0.30000000000000004
  c.message = message;
  return c;
}

// One case of every outcome in two groups, with text that needs escaping everywhere.
SuiteResult hand_made() {
  SuiteResult r;
  r.manifest = "suites/conformance.json";
  r.version = "pipediff 0.1";
  r.seconds = 12.625;
  r.cases.push_back(make_case("raster", "pass", Outcome::pass, "max_abs 0"));
  r.cases.back().figures = figures(true);
  r.cases.back().gl_version = "4.5 (Core Profile) Mesa 22.3.6";
  r.cases.push_back(make_case("raster", "fail", Outcome::fail,
                              "threshold: 2.31% of pixels (617) over tolerance 1 (limit 0.10%)"));
  r.cases.back().figures = figures(true);
  r.cases.back().folder = "cases/raster.fail";
  r.cases.push_back(make_case("raster", "phong <&\"'>", Outcome::not_supported,
                              "gl-fixed cannot do phong shading"));
  r.cases.push_back(make_case("ray", "warn", Outcome::quality_warning,
                              "within the warn policy: caf\xC3\xA9 \xEF\xBF\xBF"));
  r.cases.back().figures = figures(false);
  r.cases.back().folder = "cases/ray.warn";
  r.cases.push_back(make_case("ray", "flake", Outcome::flake, "passed on the second run"));
  r.cases.back().figures = figures(false);
  r.cases.push_back(make_case("ray", "crash", Outcome::internal_error,
                              "worker died: signal 11\x01 (SIGSEGV)\nline two"));
  r.cases.back().folder = "cases/ray.crash";  // a folder without composite.png
  r.cases.push_back(make_case("golden", "slow", Outcome::timeout, "ran past 30 s"));
  r.cases.back().a = "golden goldens/slow.png";
  r.baseline = {BaselineStatus::as_expected, BaselineStatus::new_failure,
                BaselineStatus::as_expected, BaselineStatus::as_expected,
                BaselineStatus::fixed,       BaselineStatus::as_expected,
                BaselineStatus::new_failure};
  r.run = RunIdentity{1, 1, 7, "0123456789abcdef", "fedcba9876543210"};
  return r;
}

// Shard k of n of hand_made(): its cases k-1, k-1+n, ... as --shard k/n takes them.
SuiteResult shard_of(int k, int n) {
  const SuiteResult whole = hand_made();
  SuiteResult part = whole;
  part.cases.clear();
  part.baseline.clear();
  for (std::size_t i = std::size_t(k - 1); i < whole.cases.size(); i += std::size_t(n)) {
    part.cases.push_back(whole.cases[i]);
    part.baseline.push_back(whole.baseline[i]);
  }
  part.run->shard = k;
  part.run->shards = n;
  part.seconds = 1.0 + k;
  return part;
}

void expect_same(const SuiteResult& got, const SuiteResult& want) {
  EXPECT_EQ(got.manifest, want.manifest);
  EXPECT_EQ(got.version, want.version);
  EXPECT_EQ(got.seconds, want.seconds);
  ASSERT_EQ(got.cases.size(), want.cases.size());
  for (std::size_t i = 0; i < want.cases.size(); ++i) {
    SCOPED_TRACE(want.cases[i].name);
    const CaseResult &g = got.cases[i], &w = want.cases[i];
    EXPECT_EQ(g.name, w.name);
    EXPECT_EQ(g.group, w.group);
    EXPECT_EQ(g.a, w.a);
    EXPECT_EQ(g.b, w.b);
    EXPECT_EQ(g.outcome, w.outcome);
    EXPECT_EQ(g.seconds, w.seconds);  // exactly: the doubles survive the text
    EXPECT_EQ(g.message, w.message);
    EXPECT_EQ(g.folder, w.folder);
    EXPECT_EQ(g.gl_version, w.gl_version);
    ASSERT_EQ(g.figures.has_value(), w.figures.has_value());
    if (!w.figures) continue;
    const CaseFigures &gf = *g.figures, &wf = *w.figures;
    EXPECT_EQ(gf.width, wf.width);
    EXPECT_EQ(gf.height, wf.height);
    EXPECT_EQ(gf.max_abs, wf.max_abs);
    EXPECT_EQ(gf.mean_abs, wf.mean_abs);
    EXPECT_EQ(gf.pixels_differing, wf.pixels_differing);
    EXPECT_EQ(gf.pixels_over_tolerance, wf.pixels_over_tolerance);
    EXPECT_EQ(gf.fraction_over_tolerance, wf.fraction_over_tolerance);
    EXPECT_EQ(gf.coverage, wf.coverage);
    EXPECT_EQ(gf.visibility, wf.visibility);
    EXPECT_EQ(gf.shading, wf.shading);
  }
  EXPECT_EQ(got.baseline, want.baseline);
  ASSERT_EQ(got.run.has_value(), want.run.has_value());
  if (!want.run) return;
  EXPECT_EQ(got.run->shard, want.run->shard);
  EXPECT_EQ(got.run->shards, want.run->shards);
  EXPECT_EQ(got.run->cases_in_all, want.run->cases_in_all);
  EXPECT_EQ(got.run->cases_digest, want.run->cases_digest);
  EXPECT_EQ(got.run->policy_digest, want.run->policy_digest);
}

// The InputError's message that `read` throws, or "" when it throws none.
template <typename Read>
std::string parse_error_of(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string parse_error(const std::string& text) {
  return parse_error_of([&] { parse_suite_json(text, "shard.json"); });
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// What `command` prints on stdout.
std::string output_of(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
      out.append(buffer, n);
    pclose(pipe);
  }
  return out;
}

// A composite of two small gradients and their difference, as a case's folder holds it.
void write_case_folder(const std::string& folder) {
  std::filesystem::create_directories(folder);
  Image a(64, 48), b(64, 48);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      a.at(x, y) = Rgba8{std::uint8_t(x * 4), std::uint8_t(y * 5), 128, 255};
      b.at(x, y) = Rgba8{std::uint8_t(x * 4), std::uint8_t(y * 5), std::uint8_t(x + y), 255};
    }
  }
  const CompareResult result = compare(a, b, ComparePolicy{});
  const Image heatmap = error_heatmap(result);
  save_png(folder + "/composite.png",
           composite({{&a, "A"}, {&b, "B"}, {&heatmap, "difference"}}, "max_abs 128"));
  write_output_file(folder + "/report.html", "<!doctype html><title>case</title>\n");
}

TEST(SuiteJson, RoundTripsExactly) {
  const SuiteResult r = hand_made();
  expect_same(parse_suite_json(suite_json(r), "x.json"), r);
  SuiteResult without = r;
  without.baseline.clear();
  const std::string text = suite_json(without);
  EXPECT_EQ(text.find("\"baseline"), std::string::npos);
  expect_same(parse_suite_json(text, "x.json"), without);
  expect_same(parse_suite_json(suite_json(SuiteResult{}), "empty.json"), SuiteResult{});
}

TEST(SuiteJson, OneCaseALineRoundTrips) {
  SuiteResult r = hand_made();
  r.baseline.clear();
  SuiteResult back = r;
  back.cases.clear();
  for (const CaseResult& c : r.cases) {
    const std::string line = case_json_line(c);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    back.cases.push_back(parse_case_json(line, "worker"));
  }
  expect_same(back, r);
  EXPECT_EQ(parse_error_of([] { parse_case_json("{\"name\": 1}", "worker"); }),
            "worker: case.name: expected a string, got 1");
}

TEST(SuiteJson, KeysAndCounts) {
  const nlohmann::json j = nlohmann::json::parse(suite_json(hand_made()));
  for (const char* key : {"version", "manifest", "seconds", "counts", "baseline_counts", "cases"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* outcome :
       {"Pass", "Fail", "NotSupported", "QualityWarning", "Flake", "InternalError", "Timeout"})
    EXPECT_EQ(j["counts"][outcome], 1) << outcome;
  EXPECT_EQ(j["baseline_counts"]["new_failure"], 2);
  EXPECT_EQ(j["baseline_counts"]["fixed"], 1);
  EXPECT_EQ(j["baseline_counts"]["as_expected"], 4);
  const nlohmann::json& fail = j["cases"][1];
  for (const char* key : {"name", "group", "a", "b", "outcome", "seconds", "message", "figures",
                          "folder", "gl_version", "baseline"})
    EXPECT_TRUE(fail.contains(key)) << key;
  EXPECT_EQ(fail["outcome"], "Fail");
  EXPECT_EQ(fail["baseline"], "new_failure");
  EXPECT_EQ(fail["figures"]["coverage"], 1000);
  EXPECT_TRUE(j["cases"][2]["figures"].is_null());
  EXPECT_TRUE(j["cases"][3]["figures"]["coverage"].is_null());
}

TEST(SuiteJson, RefusesMalformedInputNamingTheKey) {
  nlohmann::json j = nlohmann::json::parse(suite_json(hand_made()));
  auto with = [&](auto change) {
    nlohmann::json copy = j;
    change(copy);
    return parse_error(copy.dump());
  };
  EXPECT_NE(parse_error("{\"cases\": [").find("shard.json:1: not valid JSON"), std::string::npos);
  EXPECT_NE(parse_error("[1, 2]").find("shard.json: not a suite's JSON results"),
            std::string::npos);
  EXPECT_EQ(with([](auto& c) { c["cases"][0].erase("group"); }),
            "shard.json: cases[0]: no \"group\"");
  EXPECT_EQ(with([](auto& c) { c["cases"][1]["seconds"] = "fast"; }),
            "shard.json: cases[1].seconds: expected a number, got \"fast\"");
  EXPECT_EQ(with([](auto& c) { c["cases"][1]["figures"]["pixels_differing"] = -3; }),
            "shard.json: cases[1].figures.pixels_differing: expected a count (0 or more), got -3");
  EXPECT_NE(with([](auto& c) {
              c["cases"][2]["outcome"] = "Meh";
            }).find("shard.json: cases[2].outcome: unknown outcome 'Meh'"),
            std::string::npos);
  EXPECT_EQ(with([](auto& c) { c["cases"][4]["baseline"] = "better"; }),
            "shard.json: cases[4].baseline: unknown status 'better': use as_expected, new_failure "
            "or fixed");
  EXPECT_EQ(with([](auto& c) { c["cases"][4].erase("baseline"); }),
            "shard.json: cases: 6 of 7 cases have a baseline status: all or none must");
  EXPECT_EQ(with([](auto& c) { c["counts"]["Fail"] = 2; }),
            "shard.json: counts.Fail: says 2, the cases hold 1");
  EXPECT_EQ(with([](auto& c) { c.erase("version"); }), "shard.json: no \"version\"");
  EXPECT_EQ(with([](auto& c) { c["run"]["shard"] = "3/2"; }),
            "shard.json: run.shard: expected K/N with 1 <= K <= N, got \"3/2\"");
  // A value quoted in an error is cut short: the message does not grow with it.
  EXPECT_EQ(with([](auto& c) { c["cases"][0]["name"] = std::vector<int>(100000, 7); }),
            "shard.json: cases[0].name: expected a string, got "
            "[7,7,7,7,7,7,7,7,7,7,7,7,7,7,7,7,7,... (200001 bytes in all)");
  // Nested past the limit: one line naming where, not a crash of a recursive walk.
  EXPECT_EQ(parse_error("{\"cases\": [], \"run\": {\"shard\": " + std::string(100000, '[') +
                        std::string(100000, ']') + "}}"),
            "shard.json:1: nested deeper than 64 levels at run.shard[0][0][0][0][0][0]...; no "
            "pipediff file nests that deep");
  // A key it does not know is passed over.
  EXPECT_EQ(with([](auto& c) { c["cases"][0]["later"] = true; }), "");
}

TEST(SuiteMerge, JoinsTheShardsOfOneRun) {
  const SuiteResult whole = hand_made();
  SuiteResult first = shard_of(1, 2), second = shard_of(2, 2);
  const SuiteResult merged = merge_suite_results({parse_suite_json(suite_json(first), "1.json"),
                                                  parse_suite_json(suite_json(second), "2.json")},
                                                 {"1.json", "2.json"});
  // The shards' cases one after another, each shard in its own order.
  ASSERT_EQ(merged.cases.size(), whole.cases.size());
  for (std::size_t i = 0; i < first.cases.size(); ++i)
    EXPECT_EQ(merged.cases[i].name, first.cases[i].name);
  for (std::size_t i = 0; i < second.cases.size(); ++i)
    EXPECT_EQ(merged.cases[first.cases.size() + i].name, second.cases[i].name);
  EXPECT_EQ(merged.seconds, 3.0);  // the longest shard's
  EXPECT_EQ(merged.manifest, whole.manifest);
  ASSERT_TRUE(merged.run);
  EXPECT_EQ(merged.run->shards, 1);  // a whole run again
  EXPECT_EQ(merged.run->cases_in_all, 7u);
  EXPECT_EQ(merged.baseline.size(), 7u);
  // A shard without baseline statuses: the merged cases have none.
  second.baseline.clear();
  EXPECT_TRUE(merge_suite_results({first, second}).baseline.empty());
  // An empty shard (more shards than cases) merges too.
  SuiteResult none = shard_of(8, 8);
  EXPECT_TRUE(none.cases.empty());
  std::vector<SuiteResult> eight;
  for (int k = 1; k <= 8; ++k) eight.push_back(shard_of(k, 8));
  EXPECT_EQ(merge_suite_results(eight).cases.size(), 7u);
}

TEST(SuiteMerge, RefusesWhatIsNotTheShardsOfOneRun) {
  const SuiteResult first = shard_of(1, 3), second = shard_of(2, 3), third = shard_of(3, 3);
  auto error = [](std::vector<SuiteResult> parts) {
    return parse_error_of([&] { merge_suite_results(parts, {"1.json", "2.json", "3.json"}); });
  };
  EXPECT_EQ(error({first, third}), "shard 2/3 is missing: give the JSON results of all 3 shards");
  EXPECT_EQ(error({first, first, third}),
            "1.json (shard 1/3) and 2.json (shard 1/3) are the same shard");
  SuiteResult other = second;
  other.run->cases_digest = "another manifest";
  EXPECT_EQ(error({first, other, third}),
            "2.json (shard 2/3) drew other cases than 1.json (shard 1/3) (another manifest, or "
            "another --filter): merge the shards of one run");
  other = second;
  other.run->policy_digest = "another policy";
  EXPECT_EQ(error({first, other, third}),
            "2.json (shard 2/3) judged its cases by other policies than 1.json (shard 1/3) (the "
            "manifest's policies changed between them): run them again");
  other = second;
  other.version = "pipediff 0.2";
  EXPECT_EQ(error({first, other, third}),
            "2.json (shard 2/3) was written by pipediff 0.2, 1.json (shard 1/3) by pipediff 0.1: "
            "run every shard with one pipediff");
  other = shard_of(2, 4);
  EXPECT_EQ(error({first, other, third}),
            "2.json (shard 2/4) is one of 4 shards, 1.json (shard 1/3) one of 3");
  other = second;
  other.run.reset();
  EXPECT_EQ(error({first, other, third}),
            "2.json: says nothing of the run it is part of (no \"run\": written by an older "
            "pipediff?); run that shard again");
  other = second;
  other.cases.pop_back();
  other.baseline.pop_back();
  EXPECT_EQ(error({first, other, third}),
            "the shards hold 6 cases, their run 7: a shard was cut short or edited; run it again");
  other = second;
  other.cases.push_back(first.cases[0]);
  other.baseline.push_back(first.baseline[0]);
  EXPECT_EQ(error({first, other, third}),
            "case 'raster.pass' is in shard 1 and shard 2: merge the results of distinct shards");
}

TEST(SuiteJunit, CountsAndElements) {
  const std::string xml = suite_junit_xml(hand_made(), "out");
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"suites/"
                      "conformance.json\" tests=\"7\" failures=\"1\" errors=\"1\" skipped=\"2\" "
                      "time=\"12.625\">",
                      0),
            0u);
  EXPECT_NE(xml.find("<testsuite name=\"raster\" tests=\"3\" failures=\"1\" errors=\"0\" "
                     "skipped=\"1\" time=\"0.900\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<testcase classname=\"raster\" name=\"fail\" time=\"0.300\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"threshold: 2.31% of pixels (617) over tolerance 1 "
                     "(limit 0.10%)\" type=\"Fail\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<error message=\"ran past 30 s\" type=\"Timeout\">"), std::string::npos);
  // The crash is a failure the baseline expects: skipped, so that CI pages show new ones only.
  EXPECT_NE(xml.find("<skipped message=\"known InternalError (in the baseline): worker died"),
            std::string::npos);
  EXPECT_NE(xml.find("<skipped message=\"gl-fixed cannot do phong shading\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<system-out>Flake: failed then passed"), std::string::npos);
  EXPECT_NE(xml.find("<system-out>QualityWarning: within the warn policy"), std::string::npos);
  EXPECT_NE(xml.find("[[ATTACHMENT|out/cases/raster.fail/composite.png]]"), std::string::npos);
  EXPECT_NE(xml.find("Baseline: a new failure"), std::string::npos);
  // Escaped: the markup of a case's name, the control character, the newline, U+FFFF.
  EXPECT_NE(xml.find("name=\"phong &lt;&amp;&quot;'&gt;\""), std::string::npos);
  EXPECT_NE(xml.find("signal 11\\x01 (SIGSEGV)\\x0Aline two"), std::string::npos);
  EXPECT_NE(xml.find("caf\xC3\xA9 \\xEF\\xBF\\xBF"), std::string::npos);
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
  EXPECT_EQ(xml.find("\xEF\xBF\xBF"), std::string::npos);
}

TEST(SuiteJunit, AnIndependentParserAgrees) {
  TempDir dir;
  write_case_folder(dir.file("out/cases/raster.fail"));
  write_case_folder(dir.file("out/cases/ray.warn"));
  write_case_folder(dir.file("out/cases/ray.crash"));
  const std::string file = dir.file("junit.xml");
  write_output_file(file, suite_junit_xml(hand_made(), dir.file("out")));
  const std::string check = "python3 " + scripts + "/check_junit.py " + file;
  EXPECT_EQ(run(check + " --tests 7 --failures 1 --errors 1 --skipped 2 --attachment-exists"), 0);
  // And it notices a wrong count, and an attachment that is not there.
  EXPECT_EQ(run(check + " --tests 7 --failures 2 --errors 1 --skipped 2 >/dev/null"), 1);
  std::filesystem::remove(dir.file("out/cases/ray.crash/composite.png"));
  EXPECT_EQ(
      run(check + " --tests 7 --failures 1 --errors 1 --skipped 2 --attachment-exists >/dev/null"),
      1);
}

TEST(SuiteHtml, OnePageThatNeedsNothingBesideIt) {
  TempDir dir;
  write_case_folder(dir.file("out/cases/raster.fail"));
  write_case_folder(dir.file("out/cases/ray.warn"));
  const std::string page = suite_html(hand_made(), dir.file("out"), dir.file("html"));
  // Nothing fetched: no external script, style sheet or picture.
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  std::size_t thumbnails = 0;
  for (std::size_t at = page.find("src=\""); at != std::string::npos;
       at = page.find("src=\"", at + 1)) {
    EXPECT_EQ(page.compare(at, 27, "src=\"data:image/png;base64,"), 0);
    ++thumbnails;
  }
  EXPECT_EQ(thumbnails, 2u);
  // Each thumbnail opens at the composite's own size, where its words can be read (issue 28).
  EXPECT_NE(page.find("<details class=\"picture\"><summary"), std::string::npos);
  EXPECT_NE(page.find("details.picture[open] img.thumb{"), std::string::npos);
  EXPECT_EQ(page.find("width=\"240\""), std::string::npos);
  // The links are relative to the page's folder; the crash's folder has no composite.png.
  EXPECT_NE(page.find("href=\"../out/cases/raster.fail/report.html\""), std::string::npos);
  EXPECT_NE(page.find("composite.png: "), std::string::npos);
  // Every outcome counted, the baseline's marks, the filters.
  for (const char* outcome : {"Pass 1", "Fail 1", "NotSupported 1", "QualityWarning 1", "Flake 1",
                              "InternalError 1", "Timeout 1"})
    EXPECT_NE(page.find(outcome), std::string::npos) << outcome;
  EXPECT_NE(page.find("new failure</span>"), std::string::npos);
  EXPECT_NE(page.find("fixed</span>"), std::string::npos);
  for (const char* select : {"id=\"outcome\"", "id=\"group\"", "id=\"baseline\""})
    EXPECT_NE(page.find(select), std::string::npos) << select;
  EXPECT_NE(page.find("phong &lt;&amp;&quot;'&gt;"), std::string::npos);
}

TEST(SuiteHtml, ChromiumShowsThePageAndItsPictures) {
  TempDir dir;
  write_case_folder(dir.file("out/cases/raster.fail"));
  write_case_folder(dir.file("out/cases/ray.warn"));
  std::filesystem::create_directories(dir.file("html"));
  SuiteResult without = hand_made();
  for (CaseResult& c : without.cases) c.folder.clear();
  write_output_file(dir.file("html/text.html"),
                    suite_html(without, dir.file("out"), dir.file("html")));
  write_output_file(dir.file("html/index.html"),
                    suite_html(hand_made(), dir.file("out"), dir.file("html")));
  const std::string shoot = "bash " + scripts + "/screenshot_html.sh ";
  // The page of text and badges alone (some thousand colours, from the fonts' smoothing), then
  // with the thumbnails, whose gradients must bring a thousand more.
  const std::string text =
      output_of(shoot + dir.file("html/text.html") + " " + dir.file("text.png"));
  const std::size_t at = text.find(": ", text.find("text.png"));
  ASSERT_NE(at, std::string::npos) << text;
  const long colours = std::atol(text.c_str() + at + 2);
  EXPECT_GT(colours, 10) << text;
  EXPECT_EQ(run(shoot + dir.file("html/index.html") + " " + dir.file("shot.png") + " " +
                std::to_string(colours + 1000)),
            0);
}

// The rows the page's script leaves shown, in Chromium, opened at `address` (its filters in the
// part after #): the opening tag of each.
std::vector<std::string> shown_rows(const TempDir& dir, const std::string& address) {
  const std::string dom = output_of(
      "timeout 60 chromium --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--user-data-dir=" +
      dir.file("profile") + " --dump-dom '" + address + "' 2>/dev/null");
  std::vector<std::string> rows;
  for (std::size_t row = dom.find("<tr data-outcome="); row != std::string::npos;
       row = dom.find("<tr data-outcome=", row + 1)) {
    const std::string tag = dom.substr(row, dom.find('>', row) - row);
    if (tag.find("hidden") == std::string::npos) rows.push_back(tag);
  }
  EXPECT_NE(dom.find("<span id=\"shown\">" + std::to_string(rows.size()) + " of 7 cases</span>"),
            std::string::npos)
      << dom.substr(0, 2000);
  return rows;
}

TEST(SuiteHtml, TheFiltersHideRowsInChromium) {
  TempDir dir;
  write_output_file(dir.file("index.html"), suite_html(hand_made(), "", dir.str()));
  const std::string page = "file://" + dir.file("index.html");
  EXPECT_EQ(shown_rows(dir, page).size(), 7u);
  // Group ray: its three cases.
  const std::vector<std::string> ray = shown_rows(dir, page + "#group=ray");
  EXPECT_EQ(ray.size(), 3u);
  for (const std::string& row : ray) EXPECT_NE(row.find("data-group=\"ray\""), std::string::npos);
  // Failing and new to the baseline: raster.fail (Fail) and golden.slow (Timeout).
  const std::vector<std::string> news =
      shown_rows(dir, page + "#outcome=failing&baseline=new_failure");
  ASSERT_EQ(news.size(), 2u);
  EXPECT_NE(news[0].find("data-outcome=\"Fail\""), std::string::npos);
  EXPECT_NE(news[1].find("data-outcome=\"Timeout\""), std::string::npos);
  // One outcome and one group together.
  const std::vector<std::string> crash = shown_rows(dir, page + "#outcome=InternalError&group=ray");
  ASSERT_EQ(crash.size(), 1u);
}

}  // namespace
}  // namespace pipediff
