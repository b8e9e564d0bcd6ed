// The sweep's random numbers: the same cases from the same seed on every machine and compiler.
// std::mt19937_64's sequence is fixed by the C++ standard but its distributions are not, so the
// conversions to ranges are written here.
#pragma once

#include <cstdint>
#include <random>

namespace pipediff {

class SweepRandom {
 public:
  // Case `index` of the sweep seeded `seed`: each case has its own stream, so one case can be
  // drawn again without the others (splitmix64 mixes the two into the engine's seed).
  SweepRandom(std::uint64_t seed, std::uint64_t index)
      : engine_(mix(seed * 0x9e3779b97f4a7c15ull + index)) {}

  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * double(engine_() >> 11) * 0x1.0p-53;
  }
  // Uniform in [lo, hi], integers.
  int integer(int lo, int hi) {
    return lo + int(engine_() % std::uint64_t(hi - lo + 1));  // the bias is 2^-50 at most
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  static std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  std::mt19937_64 engine_;
};

}  // namespace pipediff
