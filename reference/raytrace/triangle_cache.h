// What a ray caster works out once per triangle rather than once per hit. A rasteriser lights a
// triangle's corners once and rakes the result across its pixels (notes 5.5); cpu-ray meets the
// triangle pixel by pixel, and the pixels of a tile meet the same few triangles again and again.
// A value here is a function of its triangle alone, so the kept copy is the one a pixel would
// have computed: keeping it changes no bit of the picture.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace pipediff {

// Direct-mapped: triangle i lives in slot i mod the slot count, replacing whatever was there.
// Neighbouring pixels meet neighbouring triangles, which meshes mostly number close together,
// so they rarely take each other's slots. One per thread: nothing is shared.
template <class Value>
class TriangleCache {
 public:
  explicit TriangleCache(std::uint32_t slots_log2 = 10) : slots_(std::size_t(1) << slots_log2) {}

  // The value of `triangle`, from make() when it is not kept.
  template <class Make>
  const Value& get(std::uint32_t triangle, Make&& make) {
    Slot& slot = slots_[triangle & (slots_.size() - 1)];
    if (slot.triangle != triangle) {
      slot.value = make();
      slot.triangle = triangle;
    }
    return slot.value;
  }

 private:
  struct Slot {
    std::uint32_t triangle = std::numeric_limits<std::uint32_t>::max();  // none yet
    Value value{};
  };
  std::vector<Slot> slots_;
};

}  // namespace pipediff
