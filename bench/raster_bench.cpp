// cpu-raster's warm frame time against llvmpipe's, frame for frame. Every pipeline draws through a
// persistent renderer (registry.h), set up before the clock: a frame is the clear, the draw, the
// readback of colour, depth and ids, and the finish. The frames of the pipelines are interleaved
// (cpu-raster gl, cpu-raster notes, gl-shader, gl-fixed, then again), so each ratio is taken
// pair by pair in one run and a burst of load on the machine hits both sides of a pair. It prints
// the medians, their spread (the 25th to 75th percentile of the frames) and the median ratio;
// then how frame time scales in triangles (UV spheres of 10k to 1M triangles at 1920x1080) and in
// pixels (cornell from 256x256 to 3840x2160), as the slope of log time against log size. First
// of all, the wall time and peak memory of whole `pipediff render` and `diff` commands.
//
// Usage: pipediff_raster_bench [--scenes cornell,bunny,bunnies] [--sizes 512x512,...]
//          [--modes flat,gouraud,phong,textured,wireframe] [--frames N] [--threads N] [--quick]
//          [--no-scaling] [--no-commands] [--pipediff PATH]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/frame_memory.h"
#include "registry/registry.h"
#include "scene/scene_file.h"

namespace pipediff {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<std::string> scenes{"cornell", "bunny", "bunnies"};
  std::vector<std::string> sizes{"512x512", "1920x1080", "3840x2160"};
  std::vector<std::string> modes{"flat", "gouraud", "phong", "textured", "wireframe"};
  int frames = 7;
  int threads = 0;
  bool scaling = true;
  bool commands = true;
  std::string pipediff = PIPEDIFF_BINARY;  // whose commands are timed: another build's, to compare
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) out.push_back(part);
  return out;
}

std::string machine_load() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double at = p * double(v.size() - 1);
  const std::size_t lo = std::size_t(at), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}
double median(const std::vector<double>& v) { return percentile(v, 0.5); }

// The least-squares slope of log y against log x: the exponent k of y ~ x^k.
double exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::string models_dir() { return PIPEDIFF_SOURCE_DIR "/third_party/models"; }

// The scene a benchmark name stands for: a built-in scene, or the bunny's OBJ.
std::string scene_spec(const std::string& name, bool textured) {
  if (name == "bunny") return models_dir() + "/bunny-58k.obj";
  if (name == "cornell" && textured) return "cornell-textured";
  return name;
}

// A UV sphere of about `triangles` triangles, as OBJ, framed by the fitted camera on load.
std::string write_sphere(int triangles) {
  const int rings = std::max(4, int(std::sqrt(triangles / 2.0)));
  const int segments = std::max(4, triangles / (2 * rings));
  const std::string path = std::filesystem::temp_directory_path().string() + "/raster-bench-" +
                           std::to_string(getpid()) + "-" + std::to_string(triangles) + ".obj";
  std::ofstream out(path);
  constexpr double pi = 3.14159265358979323846;
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const double theta = pi * r / rings, phi = 2 * pi * s / segments;
      out << "v " << std::sin(theta) * std::cos(phi) << ' ' << std::cos(theta) << ' '
          << std::sin(theta) * std::sin(phi) << '\n';
    }
  }
  auto at = [&](int r, int s) { return r * segments + (s % segments) + 1; };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      out << "f " << at(r, s) << ' ' << at(r, s + 1) << ' ' << at(r + 1, s + 1) << '\n';
      out << "f " << at(r, s) << ' ' << at(r + 1, s + 1) << ' ' << at(r + 1, s) << '\n';
    }
  }
  return path;
}

// One column of the table: a pipeline under a rules preset, through its persistent renderer.
struct Column {
  std::string label, pipeline, rules;
  std::unique_ptr<Renderer> renderer;
  std::optional<RenderRequest> request;  // empty: the pipeline cannot draw this mode
  std::vector<double> ms;
};

std::vector<Column> make_columns(int threads) {
  std::vector<Column> columns;
  for (auto [label, pipeline, rules] : {std::tuple{"cpu-raster gl", "cpu-raster", "gl"},
                                        {"cpu-raster notes", "cpu-raster", "notes"},
                                        {"gl-shader", "gl-shader", "gl"},
                                        {"gl-fixed", "gl-fixed", "gl"}}) {
    RendererOptions made;
    made.threads = threads;
    columns.push_back({label, pipeline, rules, create_renderer(pipeline, made), {}, {}});
  }
  return columns;
}

// Loads the scene into every column and fits each one's request; nothing is timed.
void prepare(std::vector<Column>& columns, const Scene& scene, const std::string& mode, int width,
             int height) {
  for (Column& c : columns) {
    c.ms.clear();
    c.request.reset();
    RenderRequest request = request_from_scene(scene);
    request.width = width;
    request.height = height;
    request.wireframe = mode == "wireframe";
    request.shading = mode == "flat"    ? Shading::flat
                      : mode == "phong" ? Shading::phong
                                        : Shading::gouraud;
    const PipelineCapabilities& capabilities = c.renderer->capabilities();
    if (!capabilities.can_shade(request.shading)) continue;
    if (request.wireframe && !capabilities.wireframe) continue;
    request.rules = fit_rules(c.rules, capabilities).rules;
    c.renderer->load(scene);
    c.renderer->render(request);  // set-up and first touch, before the clock
    c.request = request;
  }
}

// `frames` rounds, each drawing one frame of every column in turn.
void run_frames(std::vector<Column>& columns, int frames) {
  for (int f = 0; f < frames; ++f) {
    for (Column& c : columns) {
      if (!c.request) continue;
      const auto start = Clock::now();
      const Frame frame = c.renderer->render(*c.request);
      c.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      if (frame.width != c.request->width) std::abort();
    }
  }
}

// The median of the pairwise ratios of column a's frames over column b's.
std::optional<double> ratio(const Column& a, const Column& b) {
  if (a.ms.empty() || b.ms.empty()) return std::nullopt;
  std::vector<double> r;
  for (std::size_t i = 0; i < std::min(a.ms.size(), b.ms.size()); ++i)
    r.push_back(a.ms[i] / b.ms[i]);
  return median(r);
}

std::string cell(const Column& c) {
  if (c.ms.empty()) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.1f (%.1f-%.1f)", median(c.ms), percentile(c.ms, 0.25),
                percentile(c.ms, 0.75));
  return text;
}

std::string ratio_cell(std::optional<double> r) {
  if (!r) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2fx", *r);
  return text;
}

void frame_table(const Options& options) {
  std::vector<Column> columns = make_columns(options.threads);
  std::printf("\n## Warm frames, ms: median (25th-75th percentile) of %d; ratios pair by pair\n\n",
              options.frames);
  std::printf(
      "| scene | size | mode | cpu-raster gl | cpu-raster notes | gl-shader | gl-fixed | gl / "
      "gl-shader | gl / gl-fixed | notes / gl-shader |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string& name : options.scenes) {
    for (const std::string& mode : options.modes) {
      if (mode == "textured" && name != "cornell") continue;  // only cornell has a textured twin
      const Scene scene = load_scene(scene_spec(name, mode == "textured"));
      for (const std::string& size : options.sizes) {
        int width = 0, height = 0;
        if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2) {
          throw InputError("--sizes: '" + size + "' is not WxH");
        }
        prepare(columns, scene, mode, width, height);
        run_frames(columns, options.frames);
        std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
                    size.c_str(), mode.c_str(), cell(columns[0]).c_str(), cell(columns[1]).c_str(),
                    cell(columns[2]).c_str(), cell(columns[3]).c_str(),
                    ratio_cell(ratio(columns[0], columns[2])).c_str(),
                    ratio_cell(ratio(columns[0], columns[3])).c_str(),
                    ratio_cell(ratio(columns[1], columns[2])).c_str());
        std::fflush(stdout);
      }
    }
  }
}

void scaling(const Options& options) {
  std::vector<Column> columns = make_columns(options.threads);
  columns.erase(columns.begin() + 1);  // the notes' rakes: the table has them
  std::printf("\n## Scaling (Gouraud, gl rules): frame time ~ size^k, medians of %d frames\n\n",
              options.frames);
  // One row per size: each column's median, kept for the exponent printed under the rows.
  auto table = [&](const char* heading, auto&& sizes, auto&& draw_at) {
    std::printf("| %s | cpu-raster gl | gl-shader | gl-fixed |\n| --- | --- | --- | --- |\n",
                heading);
    std::vector<double> size_of;
    std::vector<std::vector<double>> times(columns.size());
    for (const auto& size : sizes) {
      const auto [label, measure] = draw_at(size);
      size_of.push_back(measure);
      std::printf("| %s |", label.c_str());
      for (std::size_t c = 0; c < columns.size(); ++c) {
        times[c].push_back(median(columns[c].ms));
        std::printf(" %.1f |", times[c].back());
      }
      std::printf("\n");
      std::fflush(stdout);
    }
    std::printf("| exponent k |");
    for (const auto& t : times) std::printf(" %.2f |", exponent(size_of, t));
    std::printf("\n\n");
  };
  table("triangles at 1920x1080", std::vector<int>{10000, 31623, 100000, 316228, 1000000},
        [&](int triangles) {
          const std::string path = write_sphere(triangles);
          const Scene scene = load_scene(path);
          std::filesystem::remove(path);
          prepare(columns, scene, "gouraud", 1920, 1080);
          run_frames(columns, options.frames);
          const std::size_t count = scene.meshes[0].triangles.size();
          return std::pair{std::to_string(count), double(count)};
        });
  const Scene cornell = load_scene("cornell");
  table("pixels (cornell)",
        std::vector<std::pair<int, int>>{
            {256, 256}, {512, 512}, {1024, 1024}, {1920, 1080}, {3840, 2160}},
        [&](std::pair<int, int> size) {
          prepare(columns, cornell, "gouraud", size.first, size.second);
          run_frames(columns, options.frames);
          return std::pair{std::to_string(size.first) + "x" + std::to_string(size.second),
                           double(size.first) * size.second};
        });
}

// Wall time and peak resident memory of one pipediff command, run as a child process.
struct CommandCost {
  double seconds = 0;
  long peak_kib = 0;
  int status = 0;
};

CommandCost run_command(const std::vector<std::string>& args) {
  std::fflush(stdout);  // or the child's copy of the buffer is printed again
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  return {std::chrono::duration<double>(Clock::now() - start).count(), usage.ru_maxrss,
          WIFEXITED(status) ? WEXITSTATUS(status) : 128};
}

void commands(const Options& options) {
  const std::string& pipediff = options.pipediff;
  const std::string out =
      std::filesystem::temp_directory_path().string() + "/raster-bench-" + std::to_string(getpid());
  std::filesystem::create_directories(out);
  const std::string threads = std::to_string(options.threads > 0 ? options.threads : 0);
  std::printf("\n## Whole commands of %s: wall seconds (median of 3) and peak RSS\n\n",
              pipediff.c_str());
  std::printf("| command | seconds | peak RSS MiB |\n| --- | --- | --- |\n");
  const std::string bunny = models_dir() + "/bunny-58k.obj";
  const std::vector<std::vector<std::string>> list = {
      {"render", "--scene", "cornell", "--size", "1920x1080"},
      {"render", "--scene", "cornell", "--size", "3840x2160"},
      {"render", "--scene", bunny, "--size", "1920x1080", "--rules", "gl"},
      {"render", "--scene", "bunnies"},
      {"render", "--scene", "bunnies", "--pipeline", "gl-shader", "--rules", "gl"},
      {"diff", "--scene", "cornell"},
      {"diff", "--scene", "cornell", "--size", "1920x1080"},
      {"diff", "--scene", "cornell", "--size", "3840x2160"},
      {"diff", "--scene", "bunnies"},
  };
  for (const auto& command : list) {
    std::vector<std::string> args = {pipediff};
    args.insert(args.end(), command.begin(), command.end());
    if (command[0] == "render") {
      args.insert(args.end(), {"-o", out + "/render.png"});
    } else {
      args.insert(args.end(), {"--out", out + "/diff"});
    }
    if (options.threads > 0) args.insert(args.end(), {"--threads", threads});
    std::vector<double> seconds;
    long peak = 0;
    for (int i = 0; i < 3; ++i) {
      std::filesystem::remove_all(out + "/diff");
      const CommandCost cost = run_command(args);
      if (cost.status >= 2)
        throw InputError("pipediff " + command[0] + " failed (exit " + std::to_string(cost.status) +
                         ")");
      seconds.push_back(cost.seconds);
      peak = std::max(peak, cost.peak_kib);
    }
    std::string shown = "pipediff";
    for (std::size_t i = 1; i < args.size(); ++i) {
      // Temporary paths as OUT and the bunny by its file name, to keep the table short.
      std::string arg = args[i];
      if (arg.rfind(out, 0) == 0) arg = "OUT";
      if (arg == bunny) arg = "bunny-58k.obj";
      shown.append(" ").append(arg);
    }
    std::printf("| `%s` | %.2f | %.0f |\n", shown.c_str(), median(seconds), double(peak) / 1024.0);
    std::fflush(stdout);
  }
  std::filesystem::remove_all(out);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(arg + ": needs a value");
      return argv[++i];
    };
    if (arg == "--scenes")
      o.scenes = split(value());
    else if (arg == "--sizes")
      o.sizes = split(value());
    else if (arg == "--modes")
      o.modes = split(value());
    else if (arg == "--frames")
      o.frames = std::max(1, std::atoi(value().c_str()));
    else if (arg == "--pipediff")
      o.pipediff = value();
    else if (arg == "--threads")
      o.threads = std::max(0, std::atoi(value().c_str()));
    else if (arg == "--quick") {
      o.sizes = {"1920x1080"};
      o.modes = {"gouraud"};
      o.scenes = {"cornell", "bunny"};
      o.scaling = o.commands = false;
    } else if (arg == "--no-scaling")
      o.scaling = false;
    else if (arg == "--no-commands")
      o.commands = false;
    else if (arg == "--help" || arg == "-h") {
      std::printf(
          "pipediff_raster_bench: cpu-raster's warm frames against llvmpipe's, pair by pair\n"
          "  --scenes LIST   cornell, bunny, bunnies (default: all three)\n"
          "  --sizes LIST    WxH,... (default: 512x512,1920x1080,3840x2160)\n"
          "  --modes LIST    flat, gouraud, phong, textured, wireframe (default: all)\n"
          "  --frames N      frames per pipeline and case (default 7)\n"
          "  --threads N     threads for cpu-raster and llvmpipe (default: the machine's cores)\n"
          "  --quick         cornell and the bunny, 1920x1080 Gouraud only\n"
          "  --no-scaling    skip the scaling exponents\n"
          "  --no-commands   skip the whole-command times and peak memory\n"
          "  --pipediff PATH the pipediff binary whose commands are timed (default: this "
          "build's)\n");
      std::exit(0);
    } else {
      throw InputError("unknown option '" + arg + "' (try --help)");
    }
  }
  return o;
}

}  // namespace
}  // namespace pipediff

int main(int argc, char** argv) {
  using namespace pipediff;
  keep_freed_frames_for_reuse();  // as pipediff's own main() does
  try {
    const Options options = parse(argc, argv);
    if (options.threads > 0) setenv("LP_NUM_THREADS", std::to_string(options.threads).c_str(), 1);
    std::printf(
        "# pipediff_raster_bench\n\nthreads: %s; load average at the start: %s\n",
        options.threads > 0 ? std::to_string(options.threads).c_str() : "the machine's cores",
        machine_load().c_str());
    // The commands first: a child's peak RSS counts the pages it shared with this process
    // until its exec, which are few before any renderer is made.
    if (options.commands) commands(options);
    frame_table(options);
    if (options.scaling) scaling(options);
    std::printf("\nload average at the end: %s\n", machine_load().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pipediff_raster_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
