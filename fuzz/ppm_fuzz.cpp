// PPM bytes (P3 and P6, comments, any maxval) through pipediff's own reader.
#include "fuzz_support.h"
#include "image/ppm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pipediff::fuzz::expect_input_error_or_success([&] {
    const std::string_view bytes = pipediff::fuzz::as_text(data, size);
    pipediff::ppm_size_from_memory(bytes, "fuzz.ppm");
    pipediff::read_ppm_from_memory(bytes, "fuzz.ppm");
  });
  return 0;
}
