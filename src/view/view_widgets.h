// Small Dear ImGui helpers the window's panels share.
#pragma once

#include <imgui.h>

#include <cstdio>
#include <string>

#include <glm/vec3.hpp>

#include "compare/diff_pictures.h"

namespace pipediff {

// A cause's colour in the mask, as text ink; "same" (the mask's dark grey) in plain grey.
inline ImVec4 cause_ink(Cause cause) {
  if (cause == Cause::none) return {0.75f, 0.75f, 0.75f, 1.0f};
  const Rgba8 c = cause_colour(cause);
  return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
}

inline std::string vec3_text(glm::vec3 v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4g %.4g %.4g", v.x, v.y, v.z);
  return text;
}

// A heading between groups of controls.
inline void section(const char* title) {
  ImGui::Spacing();
  ImGui::TextDisabled("%s", title);
  ImGui::Separator();
}

}  // namespace pipediff
