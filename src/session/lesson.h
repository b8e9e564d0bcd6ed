// pipediff lesson: one rule at a time. The same pipeline drawn on the notes' rules and with one
// rule flipped, so that the only difference between the two pictures is that rule (a pipeline
// against another mixes in every rule it cannot follow). Each rule has a built-in scene made to
// show it, small enough to see single pixels; on a scene where the flip changes nothing, the
// lesson says why from what the scene holds.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "compare/compare.h"
#include "pipeline/frame.h"
#include "pipeline/rules.h"
#include "scene/scene.h"
#include "session/render_options.h"

namespace pipediff {

// Where a rule shows: its built-in scene and what the view needs, and what to look for there.
struct LessonScene {
  RuleId rule;
  std::string_view scene;    // a built-in scene
  std::string_view size;     // "" for the scene's own
  std::string_view shading;  // "" for the scene's own
  bool wireframe = false;
  std::string_view flip_to;   // the value the lesson flips to; "" for the rule's gl value
  std::string_view pipeline;  // "" for the first that follows both values
  std::string_view look_for;  // one sentence: where the flip changes the picture
};
const LessonScene& lesson_scene(RuleId rule);

// What one lesson draws: the rule, its two values and both sides' options.
struct LessonPlan {
  const RuleDescriptor* rule = nullptr;
  int from = 0, to = 0;          // the notes' value and the flipped one
  bool own_scene = false;        // the rule's built-in scene, not one the user named
  RenderOptions notes, flipped;  // rules "notes" and "notes,RULE=VALUE"
};

// `rule_text`: a rule ("falloff") or a setting ("texture=gl-bilinear"); `options` as the command
// line gave them (an empty scene: the rule's own; an empty pipeline: the first that follows both
// values). Throws InputError naming the rules or values when `rule_text` is neither, or when the
// named pipeline cannot follow both values.
LessonPlan plan_lesson(std::string_view rule_text, RenderOptions options);

struct LessonResult {
  PreparedSide notes_side, flipped_side;
  Frame notes_frame, flipped_frame;
  CompareResult change;  // the notes frame against the flipped one
  // When the flip changed no pixel: why, from what the scene and the view hold ("no material
  // has a texture (MTL map_Kd)"), each a sentence; the last says where the rule does show.
  std::vector<std::string> why_unchanged;
};

// Draws both sides (on one renderer) and compares them.
LessonResult run_lesson(const LessonPlan& plan, const Scene& scene);

// Why flipping `rule` can change nothing on this scene drawn with this request, from its
// contents alone (lights, materials, textures, lines, shading, the camera): empty when nothing
// in it rules the change out.
std::vector<std::string> reasons_rule_cannot_act(const RuleDescriptor& rule, const Scene& scene,
                                                 const RenderRequest& request,
                                                 std::string_view pipeline);

}  // namespace pipediff
