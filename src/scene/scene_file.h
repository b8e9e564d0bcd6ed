// Scene loading: a built-in name (scenes/NAME.json), a JSON scene file, or a bare .obj that gets
// a camera fitted to its bounds and one light. Paths inside a scene file are relative to it.
#pragma once

#include <string>
#include <string_view>

#include "image/ppm.h"
#include "scene/scene.h"

namespace pipediff {

// The folder of the built-in scenes: $PIPEDIFF_SCENES_DIR, else the source tree's scenes/.
std::string scenes_dir();

// Names of the built-in scenes (the .json files of scenes_dir()), sorted.
std::vector<std::string> builtin_scene_names();

// Throws InputError naming the file (and line) on any bad input.
Scene load_scene(const std::string& spec);

// Every key a scene file may hold, by where it stands: "the scene" (the top level), "camera",
// "lights[]" and "models[]". The parser reads these and warns of any other, and
// docs/scene-files.md has a line for each (tests/unit/scene/scene_file_test.cpp holds them to it).
struct SceneFileKeys {
  std::string_view where;
  std::vector<std::string_view> keys;
};
const std::vector<SceneFileKeys>& scene_file_keys();

// The file a scene spec names: the .obj or .json given, or a built-in scene's file. Throws
// InputError listing the built-in names for anything else.
std::string scene_spec_file(const std::string& spec);

// A JSON scene file's text; `path` names it in messages, and its folder is where the models'
// relative paths start.
Scene load_scene_text(std::string_view text, const std::string& path);

// Points the camera at the scene's bounds from the front, slightly above and to the right, so
// that the whole bounding sphere fits the image height. Used when a scene has no camera.
void fit_camera_to_bounds(Scene& scene);

// Adds one white light above and behind the camera, bright enough that surfaces at the scene's
// centre receive about full intensity under the notes' inverse-square falloff.
void add_default_light(Scene& scene);

// The largest image pipediff renders: each side at most max_image_side (16384, as the largest
// image it reads), at most max_image_pixels (64 Mi) in all.
inline constexpr long long max_image_pixels = 64ll << 20;
void check_image_size(long long width, long long height, const std::string& where);

// An image size as every option, manifest key and script command writes it: "WIDTHxHEIGHT",
// digits, an x, digits and nothing else, within the limits above. The one parser of sizes
// (ImageSize is image.h's).
// Why `text` is not such a size ("'64x' is not WIDTHxHEIGHT, for example 640x480"), or "" and
// the size in `size`.
std::string image_size_problem(std::string_view text, ImageSize& size);
// Throws InputError naming `where` (the flag, key or command the text came from).
ImageSize parse_image_size(std::string_view text, const std::string& where);

}  // namespace pipediff
