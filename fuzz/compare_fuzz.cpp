// `compare` on a pair of images: the first byte picks the policy and its settings, the next two
// the length of image A, the rest is A's bytes then B's (PNG, JPEG or PPM, told apart by their
// magic). Images of one size are compared as Frames too, with primitive ids made from their
// pixels, so that the causes are classified; then the pictures a diff draws.
#include <string>

#include "compare/compare.h"
#include "compare/diff_pictures.h"
#include "fuzz_support.h"
#include "image/image.h"

namespace {

pipediff::ComparePolicy policy_from(std::uint8_t byte) {
  pipediff::ComparePolicy policy;
  policy.kind = pipediff::PolicyKind(byte % 3);
  policy.tolerance = (byte >> 2) % 4;
  policy.max_fraction = (byte >> 4) % 2 ? 0.01 : 0.0;
  policy.radius = (byte >> 5) % 3;
  policy.include_alpha = (byte >> 7) != 0;
  policy.hard_fail = policy.include_alpha ? 256 : 200;
  return policy;
}

pipediff::Frame frame_of(const pipediff::Image& image) {
  pipediff::Frame frame;
  frame.width = image.width;
  frame.height = image.height;
  frame.colour = image.pixels;
  frame.primitive.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const pipediff::Rgba8 p = image.pixels[i];
    frame.primitive[i] = p.r % 5 == 0 ? pipediff::Frame::no_primitive : p.g % 4;
  }
  return frame;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const pipediff::ComparePolicy policy = policy_from(data[0]);
  const std::size_t split = std::min<std::size_t>(size - 3, std::size_t(data[1]) << 8 | data[2]);
  const std::string a_bytes(pipediff::fuzz::as_text(data + 3, split));
  const std::string b_bytes(pipediff::fuzz::as_text(data + 3 + split, size - 3 - split));
  pipediff::fuzz::expect_input_error_or_success([&] {
    const pipediff::Image a = pipediff::load_image_from_memory(a_bytes, "a.png");
    const pipediff::Image b = pipediff::load_image_from_memory(b_bytes, "b.png");
    const pipediff::CompareResult images = pipediff::compare(a, b, policy);  // sizes checked
    const pipediff::CompareResult frames = pipediff::compare(frame_of(a), frame_of(b), policy);
    if (frames.pixels_differing != images.pixels_differing || !frames.causes) __builtin_trap();
    const pipediff::CauseCounts& causes = *frames.causes;
    if (causes.coverage + causes.visibility + causes.shading != frames.pixels_differing)
      __builtin_trap();
    pipediff::error_map(frames);
    pipediff::error_heatmap(frames);
  });
  return 0;
}
