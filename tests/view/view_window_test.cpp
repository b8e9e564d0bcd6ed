// pipediff-view's real window under Xvfb (GLFW on X11, Mesa's GLX), driven by --script through
// its input handlers. What the window shows is checked against what the command line draws
// (`pipediff render`, `pipediff diff`) and against Frames drawn here through the registry. A
// window that cannot open fails these tests: the view exits 2 and every test wants 0.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "image/image.h"
#include "pipeline/capabilities.h"
#include "registry/registry.h"
#include "scene/camera.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"
#include "sweep/random_view.h"
#include "temp_dir.h"

namespace pipediff {
namespace {

using json = nlohmann::json;

const std::string view_binary = PIPEDIFF_VIEW;
const std::string cli_binary = PIPEDIFF_CLI;
constexpr const char* view_size = "160x120";

// Runs a command through the shell, its output into `log`; returns the exit status.
int run(const std::string& command, const std::string& log) {
  const int status = std::system((command + " > " + log + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json read_json(const std::string& path) { return json::parse(read_text(path)); }

// The window under its own X server, with the script; the view's options after the script.
int run_view(const TempDir& dir, const std::string& script, int expected = 0) {
  std::ofstream(dir.file("script.txt")) << script;
  const std::string command = "xvfb-run -a -s '-screen 0 1600x900x24' " + view_binary +
                              " --scene cornell --size " + view_size + " --window 1280x720 --out " +
                              dir.file("out") + " --script " + dir.file("script.txt");
  const int status = run(command, dir.file("view.log"));
  if (status != expected) ADD_FAILURE() << command << "\n" << read_text(dir.file("view.log"));
  return status;
}

// The panel of a screenshot that shows `content` ("a", "b", "difference"), cut out.
Image panel_of(const std::string& screenshot, const std::string& content) {
  const Image shot = load_image(screenshot);
  const json layout = read_json(screenshot + ".json");
  EXPECT_EQ(layout["zoom"].get<float>(), 1.0f) << "panels are compared at 1:1";
  for (const json& p : layout["panels"]) {
    if (p["content"] != content) continue;
    const int x0 = p["x"].get<int>(), y0 = p["y"].get<int>();
    Image out(p["width"].get<int>(), p["height"].get<int>());
    for (int y = 0; y < out.height; ++y) {
      for (int x = 0; x < out.width; ++x) out.at(x, y) = shot.at(x0 + x, y0 + y);
    }
    return out;
  }
  ADD_FAILURE() << "no panel " << content << " in " << screenshot;
  return {};
}

std::size_t pixels_differing(const Image& a, const Image& b) {
  return compare(a, b, ComparePolicy{}).pixels_differing;
}

// `pipediff render` of the same scene, size and rules, as a user would type it.
Image cli_render(const TempDir& dir, const std::string& scene, const std::string& pipeline,
                 const std::string& rules, const std::string& name) {
  const std::string out = dir.file(name);
  const std::string command = cli_binary + " render --scene " + scene + " --size " + view_size +
                              " --pipeline " + pipeline + " --rules " + rules + " -o " + out;
  EXPECT_EQ(run(command, dir.file(name + ".log")), 0) << read_text(dir.file(name + ".log"));
  return load_image(out);
}

TEST(ViewWindow, PanelsShowWhatRenderDrawsBeforeAndAfterAnOrbit) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "screenshot " + dir.file("first.png") + "\n" +
                              "orbit 80 -30 4\n"
                              "save-scene " +
                              dir.file("orbited.json") + "\n" + "key escape\nscreenshot " +
                              dir.file("orbited.png") + "\nquit\n"),
            0);
  EXPECT_EQ(pixels_differing(panel_of(dir.file("first.png"), "a"),
                             cli_render(dir, "cornell", "cpu-raster", "notes", "a.png")),
            0u);
  EXPECT_EQ(pixels_differing(panel_of(dir.file("first.png"), "b"),
                             cli_render(dir, "cornell", "gl-shader", "notes", "b.png")),
            0u);
  // After the orbit: the camera the window saved draws, through the command line, what it shows.
  const Image orbited_a = panel_of(dir.file("orbited.png"), "a");
  EXPECT_GT(pixels_differing(orbited_a, panel_of(dir.file("first.png"), "a")), 1000u);
  EXPECT_EQ(pixels_differing(orbited_a, cli_render(dir, dir.file("orbited.json"), "cpu-raster",
                                                   "notes", "orbited-a.png")),
            0u);
  EXPECT_EQ(pixels_differing(
                panel_of(dir.file("orbited.png"), "b"),
                cli_render(dir, dir.file("orbited.json"), "gl-shader", "notes", "orbited-b.png")),
            0u);
}

TEST(ViewWindow, MovingTheCameraReRendersAndSetsNothingUpAgain) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "orbit 200 30 10\npan 10 5\ndolly 1.2\nreset\nstats " +
                              dir.file("stats.json") + "\n"),
            0);
  const json stats = read_json(dir.file("stats.json"));
  // The first frame, ten orbit steps, a pan, a dolly, a reset: 14 frames through one renderer
  // a side, each set up once.
  for (const char* side : {"a_setup", "b_setup"}) {
    EXPECT_EQ(stats[side]["scene_loads"], 1) << side;
    EXPECT_EQ(stats[side]["frames"], 14) << side;
  }
  EXPECT_EQ(stats["b_setup"]["contexts"], 1);
  EXPECT_EQ(stats["b_setup"]["programs"], 1);
  EXPECT_EQ(stats["b_setup"]["geometry_builds"], 1);
  EXPECT_EQ(stats["b_setup"]["framebuffers"], 1);
  EXPECT_EQ(stats["frames"], 13) << "the first frame is left out of the statistics";
}

TEST(ViewWindow, TheViewsSizeChangesAndThePanelsFollow) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "hover 150 110\nset size 96x64\ninspect " + dir.file("i.json") +
                              "\nkey escape\nscreenshot " + dir.file("small.png") + "\n"),
            0);
  EXPECT_EQ(read_text(dir.file("i.json")), "{}\n") << "the pixel lay outside the new size";
  const Image a = panel_of(dir.file("small.png"), "a");
  EXPECT_EQ(a.width, 96);
  EXPECT_EQ(a.height, 64);
  const std::string out = dir.file("render.png");
  ASSERT_EQ(run(cli_binary + " render --scene cornell --size 96x64 -o " + out, dir.file("log")), 0);
  EXPECT_EQ(pixels_differing(a, load_image(out)), 0u);
}

TEST(ViewWindow, OrbitThenResetReturnsToTheFirstPicture) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "screenshot " + dir.file("first.png") +
                              "\norbit 150 40 6\npan 20 -10\ndolly 0.8\n"
                              "key escape\nscreenshot " +
                              dir.file("moved.png") + "\nreset\n" + "key escape\nscreenshot " +
                              dir.file("reset.png") + "\n"),
            0);
  for (const char* panel : {"a", "b", "difference"}) {
    const Image first = panel_of(dir.file("first.png"), panel);
    EXPECT_GT(pixels_differing(first, panel_of(dir.file("moved.png"), panel)), 1000u) << panel;
    EXPECT_EQ(pixels_differing(first, panel_of(dir.file("reset.png"), panel)), 0u) << panel;
  }
}

TEST(ViewWindow, AScriptCommandThatFailsStopsTheWindowWithItsLine) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "view a\nkey shift\nquit\n", 2), 2);
  EXPECT_NE(read_text(dir.file("view.log")).find("script.txt:2: key: unknown key 'shift'"),
            std::string::npos)
      << read_text(dir.file("view.log"));
}

TEST(ViewWindow, ARuleToggleChangesTheFiguresAsDiffSays) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "figures " + dir.file("notes.json") +
                              "\nset a.coverage=pixel-centre\nfigures " + dir.file("toggled.json") +
                              "\nset a.coverage=rakes\nfigures " + dir.file("back.json") + "\n"),
            0);
  auto diff_report = [&](const std::string& a_rules, const std::string& name) {
    const std::string command = cli_binary + " diff --scene cornell --size " + view_size +
                                " --a cpu-raster --b gl-shader --rules notes --a-rules " + a_rules +
                                " --out " + dir.file(name);
    run(command, dir.file(name + ".log"));  // exit 1: the pictures differ
    return read_json(dir.file(name) + "/report.json");
  };
  const json notes = diff_report("notes", "diff-notes"),
             toggled = diff_report("notes,coverage=pixel-centre", "diff-toggled");
  const json window_notes = read_json(dir.file("notes.json")),
             window_toggled = read_json(dir.file("toggled.json")),
             window_back = read_json(dir.file("back.json"));
  for (const auto& [window, cli] : {std::pair{window_notes, notes}, {window_toggled, toggled}}) {
    EXPECT_EQ(window["pixels_differing"], cli["pixels_differing"]);
    EXPECT_EQ(window["max_abs"], cli["max_abs"]);
    EXPECT_EQ(window["causes"]["coverage"], cli["causes"]["coverage"]);
    EXPECT_EQ(window["causes"]["visibility"], cli["causes"]["visibility"]);
    EXPECT_EQ(window["causes"]["shading"], cli["causes"]["shading"]);
  }
  EXPECT_NE(window_notes["pixels_differing"], window_toggled["pixels_differing"]);
  EXPECT_EQ(window_back["pixels_differing"], window_notes["pixels_differing"]);
}

TEST(ViewWindow, TheInspectorShowsTheFramesValues) {
  TempDir dir;
  const int pixels[][2] = {{0, 0}, {80, 60}, {33, 97}, {150, 10}, {12, 110}, {101, 77}};
  std::string script;
  for (const auto& p : pixels) {
    const std::string name = std::to_string(p[0]) + "_" + std::to_string(p[1]);
    script += "hover " + std::to_string(p[0]) + " " + std::to_string(p[1]) + "\ninspect " +
              dir.file(name + ".json") + "\n";
  }
  ASSERT_EQ(run_view(dir, script), 0);
  // The frames, drawn here through the registry as the window's renderers draw them.
  Scene scene = load_scene("cornell");
  RenderRequest request = request_from_scene(scene);
  request.width = 160;
  request.height = 120;
  Frame frames[2];
  const char* names[2] = {"cpu-raster", "gl-shader"};
  for (int s = 0; s < 2; ++s) {
    auto renderer = create_renderer(names[s]);
    renderer->load(scene);
    RenderRequest side = request;
    side.rules = fit_rules("notes", find_pipeline(names[s])).rules;
    frames[s] = renderer->render(side);
  }
  for (const auto& p : pixels) {
    const json j = read_json(dir.file(std::to_string(p[0]) + "_" + std::to_string(p[1]) + ".json"));
    EXPECT_EQ(j["x"], p[0]);
    EXPECT_EQ(j["y"], p[1]);
    const std::size_t i = frames[0].index(p[0], p[1]);
    for (int s = 0; s < 2; ++s) {
      const json& side = j[s == 0 ? "a" : "b"];
      const Rgba8 c = frames[s].colour[i];
      EXPECT_EQ(side["rgba"], json({c.r, c.g, c.b, c.a})) << names[s] << " " << p[0] << "," << p[1];
      EXPECT_EQ(side["depth"].get<float>(), frames[s].depth[i]);
      if (frames[s].primitive[i] == Frame::no_primitive) {
        EXPECT_TRUE(side["primitive"].is_null());
      } else {
        EXPECT_EQ(side["primitive"], frames[s].primitive[i]);
      }
    }
    const Rgba8 a = frames[0].colour[i], b = frames[1].colour[i];
    EXPECT_EQ(j["difference"], json({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b),
                                     std::abs(a.a - b.a)}));
    // The CPU side's trace ends in the colour and primitive that its frame holds.
    ASSERT_TRUE(j.contains("trace")) << p[0] << "," << p[1];
    EXPECT_EQ(j["trace"]["rgba"], j["a"]["rgba"]);
    if (frames[0].primitive[i] != Frame::no_primitive) {
      EXPECT_EQ(j["trace"]["primitive"], frames[0].primitive[i]);
    }
  }
}

TEST(ViewWindow, SavesTheViewAsASceneAndADiffFolderThatDiffDrawsAgain) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "orbit -60 20 2\nset shading gouraud\nset b.falloff=gl\nsave-diff " +
                              dir.file("saved") + "\n"),
            0);
  const std::string log = read_text(dir.file("view.log"));
  const auto again = log.find("again: ");
  ASSERT_NE(again, std::string::npos) << log;
  std::string command = log.substr(again + 7);
  command = command.substr(0, command.find('\n'));
  EXPECT_NE(command.find(" --b-rules notes,"), std::string::npos) << command;
  EXPECT_NE(command.find(",falloff=gl"), std::string::npos) << command;
  // The command the window printed, with another --out, draws the same figures.
  command.replace(command.find("--out "), std::string::npos, "--out " + dir.file("again"));
  command.replace(0, std::string("pipediff").size(), cli_binary);
  run(command, dir.file("again.log"));
  const json saved = read_json(dir.file("saved/report.json")),
             redrawn = read_json(dir.file("again/report.json"));
  EXPECT_EQ(saved["pixels_differing"], redrawn["pixels_differing"]);
  EXPECT_EQ(saved["max_abs"], redrawn["max_abs"]);
  EXPECT_EQ(
      pixels_differing(load_image(dir.file("saved/a.png")), load_image(dir.file("again/a.png"))),
      0u);
  EXPECT_EQ(
      pixels_differing(load_image(dir.file("saved/b.png")), load_image(dir.file("again/b.png"))),
      0u);
}

TEST(ViewWindow, ExplainsStepsAreExplainsAndEachShowsItsAAgainstB) {
  TempDir dir;
  run(cli_binary + " explain --scene cornell --size " + view_size + " --out " + dir.file("cli"),
      dir.file("cli.log"));
  const json report = read_json(dir.file("cli/report.json"));
  std::string script = "explain\n";
  std::vector<int> drawn;
  for (int k = 0; k < int(report["steps"].size()); ++k) {
    if (report["steps"][k].contains("skipped")) continue;
    drawn.push_back(k);
    script += "step " + std::to_string(k + 1) + "\nfigures " +
              dir.file(std::to_string(k) + ".json") + "\n";
  }
  ASSERT_GE(drawn.size(), 5u);
  script += "step 0\nfigures " + dir.file("live.json") + "\n";
  ASSERT_EQ(run_view(dir, script), 0);
  for (int k : drawn) {
    const json window = read_json(dir.file(std::to_string(k) + ".json"));
    const json& after = report["steps"][k]["after"];
    EXPECT_EQ(window["pixels_differing"], after["pixels_differing"]) << k;
    EXPECT_EQ(window["max_abs"], after["max_abs"]) << k;
    EXPECT_EQ(window["causes"]["coverage"], after["causes"]["coverage"]) << k;
    EXPECT_NE(
        window["shown"].get<std::string>().find(report["steps"][k]["rule"].get<std::string>()),
        std::string::npos);
  }
  EXPECT_EQ(read_json(dir.file("live.json"))["shown"], "live");
}

TEST(ViewWindow, TheWorstViewIsTheLargestDifferenceOfTheViewsTried) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "worst 4\nfigures " + dir.file("worst.json") + "\nsave-scene " +
                              dir.file("worst-view.json") + "\n"),
            0);
  // The same four views drawn here: the sweep's generator, camera only, as the window takes it.
  Scene scene = load_scene("cornell");
  CaseLimits limits;
  limits.frame = scene_stats(scene).bounds;
  std::size_t largest = 0;
  for (int i = 0; i < 4; ++i) {
    const SweepCase view = random_case(1, i, limits);
    Scene s = scene;
    s.camera.position = view.position;
    s.camera.focal_length = view.focal_length;
    s.camera.plane_height = view.plane_height;
    look_at(s.camera, view.look_at);
    Frame frames[2];
    const char* names[2] = {"cpu-raster", "gl-shader"};
    for (int k = 0; k < 2; ++k) {
      auto renderer = create_renderer(names[k]);
      renderer->load(s);
      RenderRequest request = request_from_scene(s);
      request.width = 160;
      request.height = 120;
      request.rules = fit_rules("notes", find_pipeline(names[k])).rules;
      frames[k] = renderer->render(request);
    }
    largest = std::max(largest, compare(frames[0], frames[1], ComparePolicy{}).pixels_differing);
  }
  EXPECT_EQ(read_json(dir.file("worst.json"))["pixels_differing"], largest);
  EXPECT_GT(largest, 0u);
}

// Real X input (xdotool through Xvfb's XTEST) while the script sleeps: a click pins the
// inspector, a drag orbits, a key changes the view, through GLFW's callbacks.
TEST(ViewWindow, RealMouseAndKeysReachTheSameHandlersAsTheScript) {
  TempDir dir;
  std::ofstream(dir.file("script.txt"))
      << "screenshot " << dir.file("first.png") << "\nsleep 8000\ninspect " << dir.file("i.json")
      << "\nfigures " << dir.file("f.json") << "\nquit\n";
  std::ofstream(dir.file("drive.sh"))
      << "set -e\n"
      << view_binary << " --scene cornell --size " << view_size << " --window 1280x720 --out "
      << dir.file("out") << " --script " << dir.file("script.txt") << " &\n"
      << "view=$!\n"
      << "for _ in $(seq 300); do [ -f " << dir.file("first.png.json")
      << " ] && break; sleep 0.1; done\n"
      << "wid=$(xdotool search --sync --name '^pipediff-view$' | head -1)\n"
      << "read ax ay < <(python3 -c \"import json; p = json.load(open('"
      << dir.file("first.png.json") << "'))['panels'][0]; print(int(p['x']), int(p['y']))\")\n"
      << "xdotool mousemove --window $wid $((ax + 50)) $((ay + 40)) click 1\n"
      << "sleep 0.3\n"
      << "xdotool mousemove --window $wid $((ax + 80)) $((ay + 60)) mousedown 1 mousemove --window "
         "$wid $((ax + 100)) $((ay + 60)) mousemove --window $wid $((ax + 140)) $((ay + 60)) "
         "mouseup 1\n"
      << "sleep 0.3\n"
      << "xdotool windowfocus --sync $wid key d\n"
      << "wait $view\n";
  ASSERT_EQ(run("timeout 120 xvfb-run -a -s '-screen 0 1600x900x24' bash " + dir.file("drive.sh"),
                dir.file("drive.log")),
            0)
      << read_text(dir.file("drive.log"));
  const json inspected = read_json(dir.file("i.json")), figures = read_json(dir.file("f.json"));
  EXPECT_EQ(inspected["x"], 50);
  EXPECT_EQ(inspected["y"], 40);
  EXPECT_EQ(inspected["pinned"], true);
  EXPECT_EQ(figures["view"], "diff");
  // The drag's two moves (20 and 40 pixels) orbit as the script's own drags of 20 and 40 do.
  ASSERT_EQ(
      run_view(dir, "figures " + dir.file("start.json") + "\norbit 20 0\norbit 40 0\nfigures " +
                        dir.file("scripted.json") + "\n"),
      0);
  const json start = read_json(dir.file("start.json")),
             expected = read_json(dir.file("scripted.json"));
  EXPECT_NE(figures["camera"]["position"], start["camera"]["position"]) << "the drag orbited";
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(figures["camera"]["position"][k].get<float>(),
                expected["camera"]["position"][k].get<float>(), 1e-5f)
        << k;
  }
}

TEST(ViewWindow, NoDisplayIsOneLineAndExitTwo) {
  TempDir dir;
  const int status =
      run("env -u DISPLAY -u WAYLAND_DISPLAY " + view_binary + " --scene cornell", dir.file("log"));
  EXPECT_EQ(status, 2);
  const std::string log = read_text(dir.file("log"));
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_NE(log.find("pipediff-view: error: no display"), std::string::npos) << log;
}

TEST(ViewWindow, ABadScriptIsRefusedBeforeTheWindowOpens) {
  TempDir dir;
  std::ofstream(dir.file("bad.txt")) << "view a\norbit 1\n";
  EXPECT_EQ(
      run("env -u DISPLAY " + view_binary + " --scene cornell --script " + dir.file("bad.txt"),
          dir.file("log")),
      2);
  EXPECT_NE(read_text(dir.file("log")).find("bad.txt:2: 'orbit' takes 2 to 3 arguments, not 1"),
            std::string::npos)
      << read_text(dir.file("log"));
}

}  // namespace
}  // namespace pipediff
