// Suite manifests: every key, type and range check of manifest.cpp, the groups expanded into
// cases, the cases through the trip to a worker and back, and their digests. Generated models of
// random groups go into a folder of the fuzzer's own.
#include <string>

#include "fuzz_support.h"
#include "suite/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    const pipediff::Manifest manifest =
        pipediff::parse_manifest(pipediff::fuzz::as_text(data, size), "/tmp/fuzz/manifest.json",
                                 "/tmp/pipediff-fuzz-generated");
    const std::vector<pipediff::SuiteCase> back =
        pipediff::parse_cases_json(pipediff::cases_json(manifest.cases));
    if (back.size() != manifest.cases.size()) __builtin_trap();
    std::vector<std::size_t> all;
    for (std::size_t i = 0; i < back.size(); ++i) all.push_back(i);
    pipediff::digest_cases(back, all, {manifest.folder});
    pipediff::shard_cases(back.size(), "2/3");
  });
  return 0;
}
