// Benchmarks of compare() on two 3840x2160 RGBA images in memory, beside a memcpy of the bytes
// compare reads (both images), so the two bytes/second figures can be set side by side.
#include <cstring>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "compare/compare.h"
#include "image/image.h"

namespace pipediff {
namespace {

constexpr int width = 3840, height = 2160;

// A smooth gradient, so the images look like renders rather than noise.
Image make_picture() {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.at(x, y) = {std::uint8_t(x * 255 / width), std::uint8_t(y * 255 / height),
                        std::uint8_t((x + y) & 255), 255};
  return image;
}

// A copy with about `fraction` of its pixels changed by small amounts, seeded.
Image perturb(const Image& image, double fraction) {
  Image out = image;
  std::mt19937 random(42);
  std::bernoulli_distribution pick(fraction);
  std::uniform_int_distribution<int> delta(1, 12);
  for (Rgba8& p : out.pixels)
    if (pick(random)) p.g = std::uint8_t(std::min(255, p.g + delta(random)));
  return out;
}

const Image& picture() {
  static const Image image = make_picture();
  return image;
}

const std::size_t image_bytes = std::size_t(width) * height * sizeof(Rgba8);

void BM_CompareFewPercentDiffer(benchmark::State& state) {
  const Image& a = picture();
  const Image b = perturb(a, 0.03);
  ComparePolicy policy;
  policy.tolerance = 4;
  policy.max_fraction = 0.01;
  for (auto _ : state) {
    CompareResult r = compare(a, b, policy);
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * 2 * image_bytes);
}
BENCHMARK(BM_CompareFewPercentDiffer)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CompareIdentical(benchmark::State& state) {
  const Image& a = picture();
  const Image b = a;
  for (auto _ : state) {
    CompareResult r = compare(a, b, ComparePolicy{});
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * 2 * image_bytes);
}
BENCHMARK(BM_CompareIdentical)->Unit(benchmark::kMillisecond)->UseRealTime();

// The yardstick: copying both images' bytes once (one thread, as memcpy is).
void BM_MemcpyBothImages(benchmark::State& state) {
  std::vector<unsigned char> from(2 * image_bytes, 1), to(2 * image_bytes, 0);
  for (auto _ : state) {
    std::memcpy(to.data(), from.data(), from.size());
    benchmark::DoNotOptimize(to.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * from.size());
}
BENCHMARK(BM_MemcpyBothImages)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace pipediff

BENCHMARK_MAIN();
