// Image bytes as load_image takes them: told apart by their magic, PNG and JPEG through stb_image
// (after pipediff's own size checks), PPM through its reader.
#include <string>

#include "fuzz_support.h"
#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    const std::string bytes(pipediff::fuzz::as_text(data, size));
    pipediff::load_image_from_memory(bytes, "fuzz.png");
  });
  return 0;
}
