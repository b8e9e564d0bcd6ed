// Scene JSON: every key, value and range check of scene_file.cpp. The scene names its models
// relative to fuzz/models/ (two small OBJ files), so that models load and are placed.
#include <string>

#include "fuzz_support.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    const pipediff::Scene scene = pipediff::load_scene_text(pipediff::fuzz::as_text(data, size),
                                                            PIPEDIFF_FUZZ_MODELS_DIR "/fuzz.json");
    pipediff::scene_stats(scene);
  });
  return 0;
}
