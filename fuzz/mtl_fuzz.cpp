// MTL text: materials and their numbers. Textures name files in a folder that does not exist
// (a missing texture is a warning): the image decoders have their own target.
#include <unordered_map>

#include "fuzz_support.h"
#include "scene/mtl_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    pipediff::Scene scene;
    std::unordered_map<std::string, int> materials;
    pipediff::load_mtl_from_string(pipediff::fuzz::as_text(data, size), "fuzz.mtl",
                                   "/nonexistent-pipediff-fuzz", scene, materials);
  });
  return 0;
}
