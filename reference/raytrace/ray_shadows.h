// cpu-ray's shadow rays (notes 5 with visibility): whether a light is in sight of a point,
// asked one point at a time (RayShadows), for a block of pixels at once with the rays traced as
// packets (BlockShadows), or kept by question for the corners that triangles share
// (KeptShadows). Every way gives RayShadows' answer to the question, bit for bit.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "raytrace/bvh.h"
#include "raytrace/ray_packet.h"
#include "scene/scene.h"
#include "shading/lighting.h"

namespace pipediff {

// A 64-bit mix (splitmix64's finaliser): seeds that differ in one bit give unrelated streams.
inline std::uint64_t splitmix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Bit for bit the same three floats: the same shadow rays and the same seeds (not == : that
// takes -0 for 0).
inline bool same_bits(glm::vec3 a, glm::vec3 b) {
  for (int i = 0; i < 3; ++i)
    if (std::bit_cast<std::uint32_t>(a[i]) != std::bit_cast<std::uint32_t>(b[i])) return false;
  return true;
}

// One call of LightVisibility: how much of light `light` reaches `point`, and its answer.
struct ShadowQuestion {
  glm::vec3 point, normal;
  std::size_t light;
  int seen = 0;  // of its rays, those in sight
  float answer = 0.0f;
};

// Shadow rays. Hard: is the point light in sight? Soft: the light grown to a sphere, the
// fraction of `samples` points on it (on the disc it shows the point) in sight. Each point seeds
// its own samples from its position, so the picture is the same on any number of threads and on
// every run.
class RayShadows final : public LightVisibility {
 public:
  RayShadows(const Bvh& bvh, const std::vector<Light>& lights, int samples, float radius,
             float offset)
      : bvh_(bvh), lights_(lights), samples_(samples), radius_(radius), offset_(offset) {}

  float operator()(glm::vec3 point, glm::vec3 normal, std::size_t light) const override {
    int seen = 0;
    for_each_ray(point, normal, light,
                 [&](const Ray& ray) { seen += !bvh_.any_hit(ray, ray_t_max, ray_t_min); });
    return fraction(seen);
  }

  // operator()'s answers to many questions, their rays traced 16 at a time (any_hits: each ray
  // gets any_hit's answer).
  void answer(std::vector<ShadowQuestion>& questions) const {
    RayPacket packet;
    std::array<std::size_t, RayPacket::size> asker;
    auto trace = [&] {
      const std::uint32_t blocked = any_hits(bvh_, packet, ray_t_max, ray_t_min);
      for (int k = 0; k < packet.count; ++k) questions[asker[k]].seen += !(blocked >> k & 1u);
      packet.count = 0;
    };
    for (std::size_t q = 0; q < questions.size(); ++q) {
      const ShadowQuestion& question = questions[q];
      for_each_ray(question.point, question.normal, question.light, [&](const Ray& ray) {
        asker[packet.count] = q;
        packet.set(packet.count++, ray);
        if (packet.count == RayPacket::size) trace();
      });
    }
    if (packet.count > 0) trace();
    for (ShadowQuestion& q : questions) q.answer = fraction(q.seen);
  }

 private:
  // t runs from 0 at the ray's origin to 1 at the light; anything strictly between blocks it.
  static constexpr float ray_t_min = 1e-4f, ray_t_max = 1.0f - 1e-4f;

  // f(ray) for each shadow ray of the question, in order.
  template <class F>
  void for_each_ray(glm::vec3 point, glm::vec3 normal, std::size_t light, F&& f) const {
    const glm::vec3 centre = lights_[light].position;
    // Start just off the surface on the light's side, so the ray cannot hit its own triangle.
    const float side = glm::dot(normal, centre - point) >= 0.0f ? 1.0f : -1.0f;
    const glm::vec3 origin = point + normal * (side * offset_);
    if (samples_ <= 0) {
      f(Ray{origin, centre - origin});
      return;
    }
    std::uint64_t state =
        splitmix(std::uint64_t(std::bit_cast<std::uint32_t>(point.x)) ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(point.y)) << 21 ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(point.z)) << 42 ^ light);
    auto uniform = [&state] {  // in [0, 1)
      state = splitmix(state + 0x9e3779b97f4a7c15ull);
      return float(state >> 40) * 0x1.0p-24f;
    };
    // A sphere seen from the point is a disc facing it: sample that disc uniformly by area.
    const glm::vec3 axis = glm::normalize(origin - centre);
    const glm::vec3 helper = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 across = glm::normalize(glm::cross(axis, helper));
    const glm::vec3 up = glm::cross(axis, across);
    for (int i = 0; i < samples_; ++i) {
      const float r = radius_ * std::sqrt(uniform()), angle = 6.2831853f * uniform();
      const glm::vec3 target = centre + r * (std::cos(angle) * across + std::sin(angle) * up);
      f(Ray{origin, target - origin});
    }
  }

  // Hard: 1 or 0; soft: the fraction of the samples in sight.
  float fraction(int seen) const {
    if (samples_ <= 0) return seen ? 1.0f : 0.0f;
    return float(seen) / float(samples_);
  }

  const Bvh& bvh_;
  const std::vector<Light>& lights_;
  int samples_;
  float radius_, offset_;
};

// Phong shadows for one block of pixels: shade_point asks at each pixel whether each light is
// in sight, and the questions are known once the block's hits are. Asked beforehand, all
// together, their rays go through the BVH as packets; shade_point then finds the answers here.
// An answer goes only to the very question it was worked out for (any other is worked out
// afresh), so the pictures stay the same.
class BlockShadows final : public LightVisibility {
 public:
  BlockShadows(const RayShadows& shadows, std::size_t lights) : shadows_(shadows), lights_(lights) {
    first_.fill(none);
  }

  void clear() {
    questions_.clear();
    first_.fill(none);
  }
  // Pixel k's questions, one per light.
  void ask(int k, glm::vec3 point, glm::vec3 normal) {
    first_[k] = questions_.size();
    for (std::size_t i = 0; i < lights_; ++i) questions_.push_back({point, normal, i});
  }
  void answer() { shadows_.answer(questions_); }
  // The pixel whose questions come next.
  void at(int k) { pixel_ = k; }

  float operator()(glm::vec3 point, glm::vec3 normal, std::size_t light) const override {
    if (first_[pixel_] != none && light < lights_) {
      const ShadowQuestion& q = questions_[first_[pixel_] + light];
      if (same_bits(q.point, point) && same_bits(q.normal, normal)) return q.answer;
    }
    return shadows_(point, normal, light);
  }

 private:
  static constexpr std::size_t none = std::size_t(-1);
  const RayShadows& shadows_;
  std::size_t lights_;
  std::vector<ShadowQuestion> questions_;  // reused from block to block
  std::array<std::size_t, RayPacket::size> first_;
  int pixel_ = 0;
};

// Gouraud lights each corner of a triangle, and a vertex is a corner of about six triangles,
// each asking the same question there (the same point, normal and light). RayShadows' answer
// depends on the question alone, so it is kept here by question, bit for bit, and the shadow
// rays are traced once per vertex (and thread) rather than once per triangle. Direct-mapped
// by a hash of the question; one per thread, so the kept answers (mutable: LightVisibility
// asks through a const call) are nobody else's.
class KeptShadows final : public LightVisibility {
 public:
  explicit KeptShadows(const RayShadows& shadows) : shadows_(shadows), slots_(4096) {}

  float operator()(glm::vec3 point, glm::vec3 normal, std::size_t light) const override {
    const std::uint64_t key =
        splitmix(std::uint64_t(std::bit_cast<std::uint32_t>(point.x)) ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(point.y)) << 21 ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(point.z)) << 42 ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(normal.x)) << 7 ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(normal.y)) << 28 ^
                 std::uint64_t(std::bit_cast<std::uint32_t>(normal.z)) << 49 ^ light);
    Slot& slot = slots_[key & (slots_.size() - 1)];
    if (!slot.used || slot.question.light != light || !same_bits(slot.question.point, point) ||
        !same_bits(slot.question.normal, normal)) {
      slot.question = {point, normal, light};
      slot.question.answer = shadows_(point, normal, light);
      slot.used = true;
    }
    return slot.question.answer;
  }

 private:
  struct Slot {
    ShadowQuestion question{};
    bool used = false;
  };
  const RayShadows& shadows_;
  mutable std::vector<Slot> slots_;
};

}  // namespace pipediff
