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
#include "image/colour_map.h"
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
// `window`: its size, or empty for the window's default (1600x900).
int run_view(const TempDir& dir, const std::string& script, int expected = 0,
             const std::string& window = "1280x720") {
  std::ofstream(dir.file("script.txt")) << script;
  const std::string command = "xvfb-run -a -s '-screen 0 1600x900x24' " + view_binary +
                              " --scene cornell --size " + view_size +
                              (window.empty() ? "" : " --window " + window) + " --out " +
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

// The Cornell box at the window's size through the registry, as the window's renderers draw it,
// with `rules` fitted to the pipeline as a preset is.
Frame draw_cornell(const std::string& pipeline, const PipelineRules& rules) {
  Scene scene = load_scene("cornell");
  RenderRequest request = request_from_scene(scene);
  request.width = 160;
  request.height = 120;
  request.rules = rules;
  auto renderer = create_renderer(pipeline);
  renderer->load(scene);
  return renderer->render(request);
}

Frame draw_cornell(const std::string& pipeline, const std::string& preset) {
  return draw_cornell(pipeline, fit_rules(preset, find_pipeline(pipeline)).rules);
}

// explain's A after each of its steps: every rule whose notes and gl values differ, in the rule
// table's order, switched to GL's on top of those before it (cpu-raster follows every value).
std::vector<PipelineRules> explain_step_rules() {
  std::vector<PipelineRules> steps;
  PipelineRules rules = notes_rules();
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (rule.notes_value == rule.gl_value) continue;
    rule.set(rules, rule.gl_value);
    steps.push_back(rules);
  }
  return steps;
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
  const char* names[2] = {"cpu-raster", "gl-shader"};
  const Frame frames[2] = {draw_cornell(names[0], "notes"), draw_cornell(names[1], "notes")};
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
      // Each side's depth in its own units: the notes' 1/|z|, GL's 24-bit window z.
      const bool covered = frames[s].primitive[i] != Frame::no_primitive;
      if (s == 0) {
        EXPECT_EQ(side["depth_units"], "1/|z|");
      } else {
        EXPECT_EQ(side["depth_units"], "window z");
        const long long z24 = std::llround(double(frames[s].depth[i]) * 16777215.0);
        if (covered) {
          EXPECT_NE(
              side["depth_text"].get<std::string>().find("(24-bit: " + std::to_string(z24) + ")"),
              std::string::npos)
              << side["depth_text"];
        }
      }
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
      << dir.file("first.png.json")
      << "'))['panels'][0]; print(int(p['x']), int(p['y']))\")\n"
      // The window must draw a frame at the new position before the click, or the click lands
      // where the pointer was: on a loaded machine a frame takes a while.
      << "xdotool mousemove --window $wid $((ax + 50)) $((ay + 40))\n"
      << "sleep 0.5\n"
      << "xdotool click 1\n"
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

// The light text of a title: some pixel of the band above a panel is near white.
bool has_text(const Image& shot, int x0, int y0, int x1, int y1) {
  for (int y = std::max(0, y0); y < y1; ++y) {
    for (int x = std::max(0, x0); x < x1; ++x) {
      const Rgba8 c = shot.at(x, y);
      if (c.r > 200 && c.g > 200 && c.b > 200) return true;
    }
  }
  return false;
}

bool near(Rgba8 a, Rgba8 b) {
  return std::abs(a.r - b.r) <= 3 && std::abs(a.g - b.g) <= 3 && std::abs(a.b - b.b) <= 3;
}

json panel_place(const json& layout, const std::string& content) {
  for (const json& p : layout["panels"]) {
    if (p["content"] == content) return p;
  }
  ADD_FAILURE() << "no panel " << content;
  return json::object();
}

// The student's three tabs at the window's default size: every drop-down at least as wide as
// its longest label as Dear ImGui draws it, the side panel as wide as its tables, each panel
// titled, the difference's key under it, and B hidden while predict asks.
TEST(ViewWindow, TheControlsExplainAndPredictTabsReadWholeAtTheDefaultSize) {
  TempDir dir;
  ASSERT_EQ(run_view(dir,
                     "tab controls\nscreenshot " + dir.file("controls.png") + "\nfigures " +
                         dir.file("live.json") + "\nexplain\ntab explain\nscreenshot " +
                         dir.file("explain.png") + "\npredict\nscreenshot " +
                         dir.file("predict.png") + "\nfigures " + dir.file("predict.json") + "\n",
                     0, ""),
            0);
  const Image shot = load_image(dir.file("controls.png"));
  EXPECT_EQ(shot.width, 1600);
  EXPECT_EQ(shot.height, 900);
  const json layout = read_json(dir.file("controls.png.json"));
  const json& controls = layout["controls"];
  const float padding = controls["frame_padding_x"], arrow = controls["arrow_width"];
  ASSERT_EQ(controls["rule_combos"].size(), rule_count);
  for (const json& rule : controls["rule_combos"]) {
    for (const json& label : rule["labels"]) {
      EXPECT_GE(rule["combo_width"].get<float>(),
                label["text_width"].get<float>() + 2 * padding + arrow)
          << rule["rule"] << "=" << label["label"];
    }
  }
  const float side = controls["side_panel_width"];
  EXPECT_GE(side, controls["rules_table_width"].get<float>());
  EXPECT_GE(side, controls["explain_table_width"].get<float>());
  EXPECT_LE(side, 800.0f) << "the pictures keep half the window";
  // Each panel titled in the band above it; the difference's key (viridis, 0 to its largest
  // error) in the band below.
  for (const char* content : {"a", "b", "difference"}) {
    const json p = panel_place(layout, content);
    const int x = p["x"], y = p["y"], w = p["width"];
    EXPECT_TRUE(has_text(shot, x, y - 16, x + w, y)) << content << " has no title";
  }
  const json diff = panel_place(layout, "difference");
  const int key_y = diff["y"].get<int>() + diff["height"].get<int>() + 8;
  const int key_x = diff["x"], key_w = std::max(120, std::min(diff["width"].get<int>(), 360));
  EXPECT_TRUE(near(shot.at(key_x + 1, key_y), viridis(0.0f))) << "the key starts at 0";
  EXPECT_TRUE(near(shot.at(key_x + key_w - 2, key_y), viridis(1.0f))) << "and ends at its top";
  const json live = read_json(dir.file("live.json"));
  EXPECT_EQ(live["titles"]["a"], "A: cpu-raster, notes");
  EXPECT_EQ(live["titles"]["b"], "B: gl-shader, notes (where it can)");
  EXPECT_EQ(live["titles"]["difference"], "difference: both on the notes' rules");
  // Predict shows explain's start, named as explain names it, with B covered.
  const json predict = read_json(dir.file("predict.json"));
  EXPECT_EQ(predict["titles"]["b"], "B: gl-shader, gl");
  EXPECT_EQ(predict["titles"]["difference"], "difference: the notes against GL");
  const Image b = panel_of(dir.file("predict.png"), "b");
  EXPECT_TRUE(near(b.at(b.width / 2, b.height / 4), {44, 44, 52, 255})) << "B is hidden";
  EXPECT_GT(pixels_differing(b, draw_cornell("gl-shader", "gl").image()), 10000u);
}

TEST(ViewWindow, PredictModeAsksAboutAPixelAndRevealsTheComparersAnswers) {
  TempDir dir;
  ASSERT_EQ(run_view(dir, "predict\ninspect " + dir.file("open.json") +
                              "\nanswer brighter a\nanswer cause shading\nanswer rule falloff\n"
                              "reveal\ninspect " +
                              dir.file("revealed.json") + "\npredict\ninspect " +
                              dir.file("next.json") + "\n"),
            0);
  const json open = read_json(dir.file("open.json"));
  EXPECT_EQ(open["predict"]["revealed"], false);
  EXPECT_FALSE(open["predict"].contains("correct")) << "the answers wait for the reveal";
  EXPECT_EQ(open["b"], "hidden until reveal");
  EXPECT_EQ(open["cause"], "hidden until reveal");
  EXPECT_FALSE(open.contains("trace"));
  EXPECT_EQ(open["shown"], "explain start: the notes against GL");
  const json revealed = read_json(dir.file("revealed.json"));
  const json& p = revealed["predict"];
  ASSERT_EQ(p["revealed"], true);
  const int x = p["pixel"][0], y = p["pixel"][1];
  EXPECT_EQ(revealed["x"], x) << "the inspector is pinned at the round's pixel";
  EXPECT_EQ(revealed["y"], y);
  // explain's start drawn here: A on the notes' rules against B on GL's, and the comparer's
  // own figures at the pixel.
  const Frame a = draw_cornell("cpu-raster", "notes"), b = draw_cornell("gl-shader", "gl");
  const CompareResult start = compare(a, b, ComparePolicy{});
  const std::size_t i = a.index(x, y);
  EXPECT_GT(start.error[i], 0) << "the pixel differs";
  const Rgba8 ca = a.colour[i], cb = b.colour[i];
  EXPECT_EQ(p["a_rgba"], json({ca.r, ca.g, ca.b, ca.a}));
  EXPECT_EQ(p["b_rgba"], json({cb.r, cb.g, cb.b, cb.a}));
  EXPECT_EQ(revealed["b"]["rgba"], p["b_rgba"]);
  const int sa = ca.r + ca.g + ca.b, sb = cb.r + cb.g + cb.b;
  EXPECT_EQ(p["correct"]["brighter"], sa > sb ? "a" : sb > sa ? "b" : "same");
  static const char* causes[] = {"same", "coverage", "visibility", "shading"};
  EXPECT_EQ(p["correct"]["cause"], causes[int(start.cause_map[i])]);
  EXPECT_EQ(revealed["cause"], p["correct"]["cause"]);
  // The rule: its step is the first after which A's pixel matches B's.
  const int step = p["correct"]["step"];
  const std::vector<PipelineRules> steps = explain_step_rules();
  ASSERT_GE(step, 1) << "on the Cornell box every differing pixel matches by the end";
  for (int k = 1; k <= step; ++k) {
    const Frame after = draw_cornell("cpu-raster", steps[std::size_t(k) - 1]);
    EXPECT_EQ(compare(after, b, ComparePolicy{}).error[i] == 0, k == step) << "step " << k;
  }
  EXPECT_EQ(p["correct"]["setting"].get<std::string>().rfind(
                p["correct"]["rule"].get<std::string>() + "=", 0),
            0u);
  // The score: one point for each answer that was right.
  int right = 0;
  right += p["correct"]["brighter"] == "a";
  right += p["correct"]["cause"] == "shading";
  right += p["correct"]["rule"] == "falloff";
  EXPECT_EQ(p["score"], right);
  EXPECT_EQ(p["asked"], 3);
  EXPECT_TRUE(revealed.contains("trace")) << "the reveal shows the trace";
  const json next = read_json(dir.file("next.json"));
  EXPECT_EQ(next["predict"]["round"], 2);
  EXPECT_EQ(next["predict"]["revealed"], false);
  EXPECT_EQ(next["predict"]["score"], right);
}

TEST(ViewWindow, AnExplainStepsInspectorAndTraceFollowThatStepsRules) {
  TempDir dir;
  // falloff=gl's step, and the step before it: depth=window-z24 comes earlier in the table.
  const std::vector<PipelineRules> steps = explain_step_rules();
  int falloff = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (steps[k].falloff == Falloff::gl_attenuation && !falloff) falloff = int(k) + 1;
  }
  ASSERT_GT(falloff, 0);
  ASSERT_EQ(run_view(dir, "explain\nstep " + std::to_string(falloff) + "\nclick 80 60\ninspect " +
                              dir.file("step.json") + "\nstep 0\ninspect " + dir.file("live.json") +
                              "\n"),
            0);
  const json at_step = read_json(dir.file("step.json")), live = read_json(dir.file("live.json"));
  EXPECT_NE(at_step["shown"].get<std::string>().find("falloff=gl"), std::string::npos);
  const Frame a = draw_cornell("cpu-raster", steps[std::size_t(falloff) - 1]);
  const Rgba8 c = a.colour[a.index(80, 60)];
  EXPECT_EQ(at_step["a"]["rgba"], json({c.r, c.g, c.b, c.a})) << "the step's A frame";
  EXPECT_EQ(at_step["a"]["rules"], describe_rules(steps[std::size_t(falloff) - 1]));
  EXPECT_EQ(at_step["a"]["depth_units"], "window z") << "depth=window-z24 is an earlier step";
  ASSERT_TRUE(at_step.contains("trace"));
  EXPECT_EQ(at_step["trace"]["rgba"], at_step["a"]["rgba"]) << "traced with the step's rules";
  const auto& acted = at_step["trace"]["rules"];
  EXPECT_NE(std::find(acted.begin(), acted.end(), "falloff=gl"), acted.end()) << acted;
  // Back on the live view, the trace is the live rules' again.
  ASSERT_TRUE(live.contains("trace"));
  EXPECT_EQ(live["trace"]["rgba"], live["a"]["rgba"]);
  EXPECT_EQ(live["a"]["depth_units"], "1/|z|");
  const auto& live_acted = live["trace"]["rules"];
  EXPECT_NE(std::find(live_acted.begin(), live_acted.end(), "falloff=inverse-square"),
            live_acted.end())
      << live_acted;
}

// A change the window would have to make to follow a request is refused, as the command line
// refuses it: fixed-function GL has no per-pixel Phong, and the Cornell box asks for Phong.
TEST(ViewWindow, APipelineThatCannotDrawTheShadingIsRefusedWithTheCommandLinesReason) {
  TempDir dir;
  ASSERT_EQ(run(cli_binary +
                    " render --scene cornell --size 160x120 --pipeline gl-fixed "
                    "--shading phong -o " +
                    dir.file("x.png"),
                dir.file("cli.log")),
            2);
  std::string reason = read_text(dir.file("cli.log"));
  ASSERT_EQ(reason.rfind("pipediff: ", 0), 0u) << reason;
  reason = reason.substr(10, reason.find('\n') - 10);
  EXPECT_NE(reason.find("fixed-function GL lights vertices"), std::string::npos) << reason;
  ASSERT_EQ(run_view(dir, "set a gl-fixed\nquit\n", 2), 2);
  const std::string log = read_text(dir.file("view.log"));
  EXPECT_NE(log.find("script.txt:1: " + reason), std::string::npos) << log;
  // Asked for what it can draw, it does; Phong then is refused in the same words.
  ASSERT_EQ(run_view(dir,
                     "set shading gouraud\nset a gl-fixed\nfigures " + dir.file("f.json") +
                         "\nset shading phong\n",
                     2),
            2);
  EXPECT_EQ(read_json(dir.file("f.json"))["a"]["pipeline"], "gl-fixed");
  EXPECT_NE(read_text(dir.file("view.log")).find("script.txt:4: " + reason), std::string::npos);
}

}  // namespace
}  // namespace pipediff
