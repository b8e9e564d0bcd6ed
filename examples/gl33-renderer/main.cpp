// gl33-renderer: draws a pipediff export (`pipediff export`) with OpenGL 3.3 core and GLSL 330,
// on its own code: its OBJ reader, its shaders, its context. It shares nothing with pipediff but
// the export's JSON, which is the point: another renderer that draws the same picture.
//   gl33-renderer SCENE.json OUT.png [IDS.png]
// Exit 0 on success, 2 with one line on stderr on any error.
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "draw.h"
#include "egl_context.h"
#include "export_file.h"
#include "failure.h"
#include "geometry.h"
#include "images.h"
#include "obj_file.h"

namespace gl33 {
namespace {

// The export's id image: id = R + 256 G + 65536 B, alpha 255, white where nothing was drawn.
Picture id_picture(const Drawn& drawn) {
  Picture p{drawn.colour.width, drawn.colour.height, {}};
  p.rgba.reserve(drawn.ids.size() * 4);
  for (const std::uint32_t id : drawn.ids) {
    const std::uint32_t v = id == Drawn::no_id ? 0xFFFFFFu : id;
    p.rgba.insert(p.rgba.end(),
                  {std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16), 255});
  }
  return p;
}

int run(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    throw Failure("usage: gl33-renderer SCENE.json OUT.png [IDS.png]");
  }
  const Export scene = read_export(argv[1]);
  if (argc == 4 && scene.primitive_count >= 0xFFFFFFu) {
    throw Failure("the scene has more primitives than the id image's 24 bits can number");
  }
  std::map<std::string, ObjMesh> meshes;  // a file placed twice is read once
  for (const Model& model : scene.models) {
    if (model.file && !meshes.count(*model.file)) meshes[*model.file] = read_obj(*model.file);
  }
  const Geometry geometry = build_geometry(scene, meshes);
  // What GL decides for itself is drawn GL's way whatever the export asks: said, not refused.
  for (const std::string& rule : scene.drawn_as_gl)
    std::fprintf(stderr, "gl33-renderer: note: %s is drawn as GL draws it\n", rule.c_str());
  const EglContext context;
  const Drawn drawn = draw(scene, geometry);
  write_png(argv[2], drawn.colour);
  if (argc == 4) write_png(argv[3], id_picture(drawn));
  return 0;
}

}  // namespace
}  // namespace gl33

int main(int argc, char** argv) {
  try {
    return gl33::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gl33-renderer: %s\n", e.what());
    return 2;
  }
}
