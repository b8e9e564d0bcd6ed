// Wavefront OBJ loading into a Scene: v (with optional r g b), vt, vn, f (fans), l, p, usemtl
// and mtllib. Errors point at file:line; a missing .mtl or an unknown material is a warning.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace pipediff {

// Appends one Mesh (named `path`) to scene.meshes, its materials to scene.materials and its
// textures to scene.textures (a texture already in the scene, by resolved path, is reused),
// and returns the new mesh's index. Throws InputError with file and line when the OBJ is
// missing, unreadable or malformed; the scene is then left as it was. A file with no faces,
// lines or points loads as an empty mesh: whether that is an error is the caller's call.
int load_obj(const std::string& path, Scene& scene);

// The same on OBJ text in memory: `name` is the mesh name and the file in messages; mtllib
// files are looked up relative to base_dir.
int load_obj_from_string(std::string_view text, const std::string& name,
                         const std::string& base_dir, Scene& scene);

}  // namespace pipediff
