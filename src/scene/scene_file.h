// Scene loading: a built-in name (scenes/NAME.json), a JSON scene file, or a bare .obj that gets
// a camera fitted to its bounds and one light. Paths inside a scene file are relative to it.
#pragma once

#include <string>

#include "scene/scene.h"

namespace pipediff {

// The folder of the built-in scenes: $PIPEDIFF_SCENES_DIR, else the source tree's scenes/.
std::string scenes_dir();

// Names of the built-in scenes (the .json files of scenes_dir()), sorted.
std::vector<std::string> builtin_scene_names();

// Throws InputError naming the file (and line) on any bad input.
Scene load_scene(const std::string& spec);

// Points the camera at the scene's bounds from the front, slightly above and to the right, so
// that the whole bounding sphere fits the image height. Used when a scene has no camera.
void fit_camera_to_bounds(Scene& scene);

// Adds one white light above and behind the camera, bright enough that surfaces at the scene's
// centre receive about full intensity under the notes' inverse-square falloff.
void add_default_light(Scene& scene);

// The largest image pipediff renders: each side at most 16384, at most 64 Mi pixels in all.
void check_image_size(int width, int height, const std::string& where);

}  // namespace pipediff
