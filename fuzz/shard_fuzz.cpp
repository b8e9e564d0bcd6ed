// A suite's JSON results as --merge reads a shard: every key and type check of suite_json.cpp,
// then what a merge does with it (held to the run it claims to be part of, merged with itself,
// which must be refused), and the reports written from what parsed.
#include <string>

#include "fuzz_support.h"
#include "suite/junit_report.h"
#include "suite/suite_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    const std::string text(pipediff::fuzz::as_text(data, size));
    const pipediff::SuiteResult shard = pipediff::parse_suite_json(text, "shard.json");
    // What parsed writes out and reads back the same.
    const pipediff::SuiteResult again =
        pipediff::parse_suite_json(pipediff::suite_json(shard), "again.json");
    if (again.cases.size() != shard.cases.size()) __builtin_trap();
    pipediff::suite_junit_xml(shard, "out");
    try {
      pipediff::merge_suite_results({shard}, {"shard.json"});
    } catch (const pipediff::InputError&) {
    }
    pipediff::merge_suite_results({shard, again}, {"shard.json", "again.json"});
  });
  return 0;
}
