// OBJ text: the loader, the triangulation of its faces and the scene statistics. An `mtllib`
// names files in a folder that does not exist: the MTL reader has its own target.
#include "fuzz_support.h"
#include "scene/obj_loader.h"
#include "scene/scene_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    pipediff::Scene scene;
    pipediff::load_obj_from_string(pipediff::fuzz::as_text(data, size), "fuzz.obj",
                                   "/nonexistent-pipediff-fuzz", scene);
    pipediff::scene_stats(scene);
  });
  return 0;
}
