// The pipelines the CLI can run, by the names of DESIGN.md.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/frame.h"
#include "pipeline/render_request.h"
#include "pipeline/rules.h"
#include "scene/scene.h"

namespace pipediff {

struct Pipeline {
  std::string name;
  std::string description;
  RuleSupport supports;
  std::function<bool(Shading)> can_shade;
  std::string shading_limit;  // why, when can_shade refuses a mode
  std::function<Frame(const Scene&, const RenderRequest&)> render;
};

const std::vector<Pipeline>& pipelines();

// Throws InputError listing the available pipelines when `name` is not one of them.
const Pipeline& find_pipeline(const std::string& name);

}  // namespace pipediff
