// Suite manifests: every key, type and range check of manifest.cpp, the groups expanded into
// cases, the cases through the trip to a worker and back, and their digests. Generated models of
// random groups go into a folder of the fuzzer's own. A random group over the model sets that
// load many or large models (all, assimp, builtin, bunny, bunnies, generated) takes a second an
// input, and their loading is the OBJ fuzzer's and the sweep tests' to check: such inputs are
// passed over, so that the parsing gets its millions of runs. For the same reason a manifest here
// holds at most 500 cases, not a million: 88,880 random views took 12 s to make and send
// under the sanitizers, and the cap's refusal is what such an input meets.
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "suite/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = pipediff::fuzz::as_text(data, size);
  for (std::string_view heavy : {"all", "assimp", "bunn", "builtin", "generated"}) {
    if (text.find(heavy) != text.npos) return 0;
  }
  pipediff::fuzz::expect_input_error_or_success([&] {
    const pipediff::Manifest manifest = pipediff::parse_manifest(
        text, "/tmp/fuzz/manifest.json", "/tmp/pipediff-fuzz-generated", 500);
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
