// An enum's values by name: a table of names in the enum's order, read one way to name a value
// and the other to find the value a name names. The shadings and the policy kinds are such
// tables (scene/scene.h, compare/compare.h).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace pipediff {

// The value `name` names in `names` (indexed by the enum's values); false when it names none.
template <class Enum, std::size_t N>
bool value_named(const std::array<std::string_view, N>& names, std::string_view name, Enum& value) {
  for (std::size_t k = 0; k < N; ++k) {
    if (name == names[k]) {
      value = Enum(k);
      return true;
    }
  }
  return false;
}

// "'toon'; use flat, gouraud or phong": the name and the ones it could have been.
template <std::size_t N>
std::string not_one_of(const std::array<std::string_view, N>& names, std::string_view name) {
  std::string text = "'" + std::string(name) + "'; use ";
  for (std::size_t k = 0; k < N; ++k) {
    text += std::string(k == 0 ? "" : k + 1 == N ? " or " : ", ") + std::string(names[k]);
  }
  return text;
}

}  // namespace pipediff
