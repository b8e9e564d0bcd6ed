// The sweep's generated meshes (generated_models.h), written as OBJ text.
#include "sweep/generated_models.h"

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <functional>

#include "base/output_file.h"

namespace pipediff {
namespace {

constexpr double pi = 3.14159265358979323846;

// An OBJ under construction: positions (optionally coloured), texture coordinates, normals and
// faces of 1-based indices, as the format has them.
struct ObjText {
  std::string text;
  int positions = 0, uvs = 0, normals = 0;

  void line(const char* format, ...) __attribute__((format(printf, 2, 3))) {
    char buffer[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    text += buffer;
    text += '\n';
  }
  int position(double x, double y, double z) {
    line("v %.9g %.9g %.9g", x, y, z);
    return ++positions;
  }
  int coloured(double x, double y, double z, double r, double g, double b) {
    line("v %.9g %.9g %.9g %.6g %.6g %.6g", x, y, z, r, g, b);
    return ++positions;
  }
  int uv(double u, double v) {
    line("vt %.9g %.9g", u, v);
    return ++uvs;
  }
  int normal(double x, double y, double z) {
    line("vn %.9g %.9g %.9g", x, y, z);
    return ++normals;
  }
  void triangle(int a, int b, int c) { line("f %d %d %d", a, b, c); }
  // Corners as position/uv.
  void textured(int a, int ta, int b, int tb, int c, int tc) {
    line("f %d/%d %d/%d %d/%d", a, ta, b, tb, c, tc);
  }
  // Corners as position//normal.
  void smooth(int a, int na, int b, int nb, int c, int nc) {
    line("f %d//%d %d//%d %d//%d", a, na, b, nb, c, nc);
  }
};

// A latitude-longitude sphere, counter-clockwise seen from outside, with normals; `colour`
// gives each vertex's colour from its unit direction, or nothing.
void sphere(ObjText& obj, double cx, double cy, double cz, double radius, int slices, int stacks,
            const std::function<void(double, double, double, double*)>& colour = {}) {
  const int first = obj.positions + 1, first_normal = obj.normals + 1;
  for (int j = 0; j <= stacks; ++j) {
    const double theta = pi * j / stacks;  // from the north pole
    for (int i = 0; i <= slices; ++i) {
      const double phi = 2.0 * pi * i / slices;
      const double x = std::sin(theta) * std::cos(phi), y = std::cos(theta),
                   z = -std::sin(theta) * std::sin(phi);
      if (colour) {
        double rgb[3];
        colour(x, y, z, rgb);
        obj.coloured(cx + radius * x, cy + radius * y, cz + radius * z, rgb[0], rgb[1], rgb[2]);
      } else {
        obj.position(cx + radius * x, cy + radius * y, cz + radius * z);
      }
      obj.normal(x, y, z);
    }
  }
  // One normal a position: the k-th of each belong together.
  auto corner = [&](int i, int j) { return j * (slices + 1) + i; };
  auto face = [&](int a, int b, int c) {
    obj.smooth(first + a, first_normal + a, first + b, first_normal + b, first + c,
               first_normal + c);
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      if (j > 0) face(corner(i, j), corner(i, j + 1), corner(i + 1, j));
      if (j + 1 < stacks) face(corner(i + 1, j), corner(i, j + 1), corner(i + 1, j + 1));
    }
  }
}

// An axis-aligned box of 12 triangles facing out, no normals (the loader derives them);
// `corner_colour` colours each of the 8 corners by its position in the box, or not at all.
void box(ObjText& obj, double x0, double y0, double z0, double x1, double y1, double z1,
         bool corner_colour) {
  int v[8];
  for (int k = 0; k < 8; ++k) {
    const double x = k & 1 ? x1 : x0, y = k & 2 ? y1 : y0, z = k & 4 ? z1 : z0;
    v[k] = corner_colour ? obj.coloured(x, y, z, k & 1, (k >> 1) & 1, (k >> 2) & 1)
                         : obj.position(x, y, z);
  }
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    obj.triangle(v[f[0]], v[f[1]], v[f[2]]);
    obj.triangle(v[f[0]], v[f[2]], v[f[3]]);
  }
}

// A texture of distinct texels (a hash of its position), so that a lookup one texel off shows.
std::string texel_ppm(int width, int height) {
  std::string ppm = "P3\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint32_t h = std::uint32_t(x * 73856093) ^ std::uint32_t(y * 19349663);
      h = (h ^ (h >> 13)) * 0x5bd1e995u;
      ppm += std::to_string(40 + (h & 0xff) % 216) + " " +
             std::to_string(40 + (h >> 8 & 0xff) % 216) + " " +
             std::to_string(40 + (h >> 16 & 0xff) % 216) + "\n";
    }
  }
  return ppm;
}

// `map` is the map_Kd statement's options and file: "texels.ppm", "-clamp on texels.ppm".
std::string material(const std::string& name, const std::string& map) {
  return "newmtl " + name + "\nKd 1 1 1\nKs 0.3 0.3 0.3\nNs 24\nmap_Kd " + map + "\n";
}

// A square grid in the plane y = 0 from (x - half, -half) to (x + half, half), n x n cells,
// facing up, with texture coordinates running from uv0 to uv1 across it.
void textured_grid(ObjText& obj, double half, int n, double uv0, double uv1, double x = 0.0) {
  const int first = obj.positions + 1, first_uv = obj.uvs + 1;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      obj.position(x - half + 2.0 * half * i / n, 0.0, half - 2.0 * half * j / n);
      obj.uv(uv0 + (uv1 - uv0) * i / n, uv0 + (uv1 - uv0) * j / n);
    }
  }
  auto at = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      obj.textured(first + a, first_uv + a, first + b, first_uv + b, first + c, first_uv + c);
      obj.textured(first + a, first_uv + a, first + c, first_uv + c, first + d, first_uv + d);
    }
  }
}

Bounds bounds_of(double x0, double y0, double z0, double x1, double y1, double z1) {
  Bounds b;
  b.add({float(x0), float(y0), float(z0)});
  b.add({float(x1), float(y1), float(z1)});
  return b;
}

}  // namespace

std::vector<GeneratedModel> write_generated_models(const std::string& folder) {
  std::vector<GeneratedModel> models;
  auto write = [&](const std::string& name, const ObjText& obj) {
    const std::string file = folder + "/" + name + ".obj";
    write_output_file(file, "# made by pipediff sweep: " + name + "\n" + obj.text);
    models.emplace_back();
    models.back().name = name;
    models.back().file = file;
    return &models.back();
  };

  {  // Colours per vertex: smooth over a sphere, one per corner of a box.
    ObjText obj;
    sphere(obj, -1.2, 0, 0, 1.0, 24, 16, [](double x, double y, double z, double* rgb) {
      rgb[0] = 0.5 + 0.5 * x, rgb[1] = 0.5 + 0.5 * y, rgb[2] = 0.5 + 0.5 * z;
    });
    box(obj, 0.4, -0.8, -0.8, 2.0, 0.8, 0.8, true);
    write("vertex-colours", obj);
  }
  {  // Textures of odd sizes, repeated (coordinates from -1.5 to 2.5) and clamped (-0.6 to
     // 1.6, MTL's -clamp on), and a grid whose every corner lies on a texel edge of a 13 x 11
     // texture.
    write_output_file(folder + "/texels-7x5.ppm", texel_ppm(7, 5));
    write_output_file(folder + "/texels-13x11.ppm", texel_ppm(13, 11));
    write_output_file(folder + "/textures.mtl",
                      material("repeat", "texels-7x5.ppm") + material("edges", "texels-13x11.ppm") +
                          material("clamped", "-clamp on texels-7x5.ppm"));
    ObjText obj;
    obj.line("mtllib textures.mtl");
    obj.line("usemtl repeat");
    textured_grid(obj, 1.0, 6, -1.5, 2.5);
    obj.line("usemtl clamped");
    textured_grid(obj, 0.6, 4, -0.6, 1.6, 1.7);
    obj.line("usemtl edges");
    const int first = obj.positions + 1, first_uv = obj.uvs + 1;
    constexpr int w = 13, h = 11;
    for (int j = 0; j <= h; ++j) {
      for (int i = 0; i <= w; ++i) {
        obj.position(-1.0 + 2.0 * i / w, 0.05 + 1.6 * j / h, -1.0);
        obj.uv(double(i) / w, double(j) / h);
      }
    }
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const int a = j * (w + 1) + i, b = a + 1, c = a + w + 2, d = a + w + 1;
        obj.textured(first + a, first_uv + a, first + b, first_uv + b, first + c, first_uv + c);
        obj.textured(first + a, first_uv + a, first + c, first_uv + c, first + d, first_uv + d);
      }
    }
    write("textures", obj);
  }
  {  // Slivers: a fan of 240 triangles 1.5 degrees wide with every other corner pulled in, long
     // needles 0.001 wide at their base, and triangles whose middle corner lies 1e-4 off the line
     // through the other two.
    ObjText obj;
    const int centre = obj.position(0, 0, 0);
    int previous = obj.position(1, 0, 0);
    for (int i = 1; i <= 240; ++i) {
      const double a = i * 1.5 * pi / 180.0;
      const int next =
          obj.position(std::cos(a), std::sin(a) * (i % 2 ? 0.2 : 1.0), 0.1 * std::sin(3 * a));
      obj.triangle(centre, previous, next);
      previous = next;
    }
    for (int i = 0; i < 40; ++i) {
      const double x = -1.0 + i * 0.05;
      const int a = obj.position(x, -1.2, 0), b = obj.position(x + 0.001, -1.2, 0),
                c = obj.position(x + 0.3, 1.2, 0.2);
      obj.triangle(a, b, c);
      const int d = obj.position(x, -1.4, 0.3), e = obj.position(x + 0.5, -1.4 + 1e-4, 0.3),
                f = obj.position(x + 1.0, -1.4, 0.3);
      obj.triangle(d, e, f);
    }
    write("slivers", obj);
  }
  {  // A ground 1,000 units wide in a 24 x 24 grid, with a box at its centre that the views
     // frame: the ground crosses the near plane and the picture's edges in nearly every view.
    ObjText obj;
    const int first = obj.positions + 1;
    constexpr int n = 24;
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i)
        obj.position(-500.0 + 1000.0 * i / n, 0.0, 500.0 - 1000.0 * j / n);
    }
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int a = first + j * (n + 1) + i;
        obj.triangle(a, a + 1, a + n + 2);
        obj.triangle(a, a + n + 2, a + n + 1);
      }
    }
    box(obj, -0.5, 0.0, -0.5, 0.5, 1.0, 0.5, false);
    write("ground", obj)->frame = bounds_of(-0.5, 0.0, -0.5, 0.5, 1.0, 0.5);
  }
  {  // Far from the origin and large, then near it and small.
    ObjText large;
    sphere(large, 3e5, 1e5, -2e5, 2e4, 20, 12);
    box(large, 3.1e5, 0.9e5, -2.1e5, 3.3e5, 1.1e5, -1.9e5, false);
    write("large", large);
    ObjText small;
    sphere(small, 1e-3, -5e-4, 2e-3, 2e-4, 20, 12);
    box(small, 1.25e-3, -6e-4, 1.9e-3, 1.4e-3, -4e-4, 2.1e-3, false);
    write("small", small);
  }
  {  // Round materials, as users write them: Kd in tenths, eighths and bytes (125/255 as an
     // exporter prints it), white, Ks in tenths; and 1x1 textures of byte colours, so that every
     // textured pixel is one texel's colour lit. With round ambients and lights (random_view.h)
     // lit colours land on rounding ties. The shapes stand apart, above the two textured grids.
    write_output_file(folder + "/one-texel.ppm", "P3\n1 1\n255\n125 115 135\n");
    write_output_file(folder + "/one-texel-bright.ppm", "P3\n1 1\n255\n51 204 255\n");
    write_output_file(
        folder + "/round.mtl",
        "newmtl white\nKd 1 1 1\nKs 0 0 0\nNs 1\n"
        "newmtl tenths\nKd 0.8 0.6 0.4\nKs 0.1 0.1 0.1\nNs 10\n"
        "newmtl eighths\nKd 0.5 0.25 0.125\nKs 0.25 0.25 0.25\nNs 16\n"
        "newmtl bytes\nKd 0.490196 0.45098 0.529412\nKs 0.2 0.2 0.2\nNs 32\n"
        "newmtl texel\nKd 1 1 1\nKs 0 0 0\nNs 1\nmap_Kd one-texel.ppm\n"
        "newmtl texel-bright\nKd 0.5 0.5 0.5\nKs 0.1 0.1 0.1\nNs 8\nmap_Kd one-texel-bright.ppm\n");
    ObjText obj;
    obj.line("mtllib round.mtl");
    obj.line("usemtl white");
    sphere(obj, -1.2, 1.0, 0.0, 0.8, 20, 12);
    obj.line("usemtl tenths");
    box(obj, 0.2, 0.2, -0.8, 1.4, 1.4, 0.4, false);
    obj.line("usemtl eighths");
    sphere(obj, 0.8, 2.1, 0.6, 0.5, 16, 10);
    obj.line("usemtl bytes");
    box(obj, -0.6, 1.9, -1.2, 0.2, 2.7, -0.4, false);
    obj.line("usemtl texel");
    textured_grid(obj, 0.9, 3, 0.0, 1.0, -0.4);
    obj.line("usemtl texel-bright");
    textured_grid(obj, 0.5, 2, -0.5, 1.5, 1.6);
    write("round", obj);
  }
  {  // Many lights on a sphere and a box.
    ObjText obj;
    sphere(obj, 0, 0, 0, 1.0, 32, 20);
    box(obj, 1.2, -1.0, -0.6, 2.4, 0.2, 0.6, false);
    write("lights", obj)->max_lights = 6;
  }
  return models;
}

}  // namespace pipediff
