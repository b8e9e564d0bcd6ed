// pipediff-view: the window. Two pipelines draw the same scene under one camera on a worker
// thread (frame_worker.h); the window shows A | B | difference or one of them, inspects a
// pixel, moves the camera, flips rules, runs explain and saves what it shows as a scene file
// and a diff folder. Every input, from the mouse, the keys or a --script, goes through the
// same handlers (on_cursor, on_button, on_scroll, on_key and the setters below them).
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "compare/compare.h"
#include "session/policy_options.h"
#include "session/render_options.h"
#include "view/display_texture.h"
#include "view/frame_worker.h"
#include "view/orbit_camera.h"
#include "view/panel_layout.h"
#include "view/predict.h"
#include "view/script.h"
#include "view/view_labels.h"

struct GLFWwindow;

namespace pipediff {

// The side panel is as wide as its widest table needs (view_labels.h), and no narrower than this.
inline constexpr float min_side_panel_width = 430.0f;
inline constexpr float status_bar_height = 26.0f;
// Room above the pictures for their titles (three lines) and below for the keys.
inline constexpr float title_band = 48.0f;
inline constexpr float key_band = 40.0f;
// explain_step_'s value for explain's start, the notes against GL (predict mode shows it).
inline constexpr int start_step = -1;

// The keys, as the Keys tab and the README list them.
inline constexpr const char* view_keys_text =
    "S  A | B | difference side by side\n"
    "A  A alone     B  B alone\n"
    "D  the difference (viridis, log scale)\n"
    "M  the cause mask (coverage, visibility, shading)\n"
    "K  blink: A, B while Space is held; T blinks on its own\n"
    "W  wipe: drag the split line between A and B\n"
    "wheel  zoom about the pointer; F fits, 1 is 1:1\n"
    "middle-drag or Ctrl-drag  move the picture\n"
    "drag  orbit the camera about its target (notes 2)\n"
    "right-drag  pan the camera\n"
    "Ctrl-wheel, PageUp/PageDown, + and -  dolly\n"
    "Shift-arrows  orbit by 5 degrees; Ctrl-arrows pan\n"
    "Home or R  the scene's camera again\n"
    "hover  inspect a pixel; click pins it; arrows move it; Esc lets go\n"
    "G  inspect the pixel that differs most\n"
    "E  explain this view    P  screenshot    Ctrl-Q  quit\n"
    "Predict tab: guess a pixel's brighter side, cause and rule\n";

// The side panel's tabs, as the script's `tab NAME` names them, in their order.
inline constexpr const char* view_tabs[] = {"inspector", "controls", "explain",
                                            "predict",   "save",     "keys"};

// The command line: diff's options, and the window's own.
struct ViewOptions {
  RenderOptions render;
  std::string a = "cpu-raster", b = "gl-shader";
  std::string a_rules, b_rules, a_context, b_context;  // empty: --rules, --context
  PolicyOptions policy;
  std::string script;
  std::string window = "1600x900";
  std::string out = "pipediff-view";  // where saves and screenshots go
};

// One side as the window holds it: a pipeline, its context, its rules.
struct SideChoice {
  std::string pipeline, context;
  PipelineRules rules;
  std::vector<std::string> kept;  // rules the last preset could not set on this pipeline
  std::string asked;  // the rules asked for, a --rules text: the panels' titles name them
};

// What the pictures, the figures and the inspector show: the live view, or one of explain's
// comparisons (its start or a step), with the rules each side drew it with.
struct ShownView {
  const Frame* a = nullptr;
  const Frame* b = nullptr;
  const CompareResult* figures = nullptr;
  PipelineRules a_rules, b_rules;
  std::string a_asked, b_asked;  // --rules texts, for the titles
  std::string name;              // "live", "explain start: ...", "explain step 3: near=clip"
};

class ViewApp {
 public:
  // Loads the scene and checks every option; throws InputError before any window opens.
  explicit ViewApp(const ViewOptions& options);
  ~ViewApp();

  // Opens the window and runs until it closes or the script quits; returns the exit code.
  // Throws InputError when there is no display or no GL for the window.
  int run();

  // ---- The input handlers: GLFW's callbacks and the script both call these.
  void on_cursor(glm::vec2 window_point);
  void on_button(int button, bool pressed, int mods);
  void on_scroll(float wheel_steps, int mods);
  void on_key(int key, bool pressed, int mods);

 private:
  // ---- State changes, each asking for a new frame where the picture changes.
  void set_mode(ViewMode mode);
  void set_pipeline(int side, const std::string& pipeline);  // throws InputError if it cannot
  std::string pipeline_refusal(int side, const std::string& pipeline) const;  // why not, or empty
  void set_context(int side, const std::string& context);
  void set_rule(int side, RuleId rule, int value);  // side -1: both
  void apply_preset(const std::string& preset);
  void set_shading(Shading shading);
  void set_size(int width, int height);
  void request_frame();
  void request_explain();
  void start_worst_view(int views);
  void move_inspector(glm::ivec2 pixel, bool pin);
  void show_step(int step);  // 0: the live view; k: explain's step k; start_step: its start
  void update_widths();      // the controls' widths from their labels (view_labels.h)
  void fail(const std::string& why);  // a visible status line; a script stops with exit 2

  // ---- One pass of the main loop.
  void take_results();
  void draw_interface();
  void draw_pictures();
  void draw_panel(const PanelPlace& panel, const ShownView& shown);
  void draw_wipe(const Rect& panel);
  void draw_cells(const PanelPlace& panel, const ShownView& shown);
  void draw_side_panel();
  void draw_controls();
  void draw_figures();
  void draw_inspector();
  void draw_pixel_values(const ShownView& shown, std::size_t i);
  void draw_trace();
  void draw_explain();
  void draw_explain_table(const ExplainResult& r);
  void draw_predict();
  std::string panel_title(PanelContent content, const ShownView& shown) const;
  void draw_titles(const PanelPlace& panel, const ShownView& shown);
  void draw_key(const PanelPlace& panel, const ShownView& shown);
  void draw_save();
  void draw_keys();
  void draw_status_bar();

  // ---- Saving.
  std::string save_scene(const std::string& path);
  std::string save_diff(const std::string& folder);
  std::string save_screenshot(const std::string& path);
  std::string diff_command(const std::string& scene_path, const std::string& out) const;
  std::string inspector_json() const;
  std::string figures_json() const;

  // ---- The script.
  void script_tick();
  bool settled() const;
  void run_script_command(const ScriptCommand& command);
  void run_set_command(const ScriptCommand& command);
  void run_predict_command(const ScriptCommand& command);  // predict, answer, reveal
  // A round on explain's start, explaining the view first if need be; why it cannot, or empty.
  std::string start_predict();
  void drag(int button, glm::vec2 delta);

  PreparedSide prepare(int side) const;
  Rect picture_area() const;
  std::vector<PanelPlace> panels() const;
  ShownView shown() const;  // the live view, or explain's chosen comparison
  bool b_hidden() const { return predict_.open(); }  // predict mode keeps B to the reveal
  int traced_side() const;
  void request_trace();
  nlohmann::json controls_json() const;  // the widths the layout gave, for screenshot's JSON

  ViewOptions options_;
  Scene scene_;  // the worker draws it; only the worker writes its camera
  glm::vec3 centre_{0.0f};
  OrbitCamera camera_;
  ComparePolicy policy_;
  SideChoice sides_[2];
  Shading shading_;
  int width_, height_;
  bool wireframe_;
  Shadows shadows_;
  std::string side_error_;  // why the current choices cannot be drawn

  std::unique_ptr<FrameWorker> worker_;
  std::uint64_t generation_ = 0;
  std::map<std::uint64_t, std::chrono::steady_clock::time_point> asked_at_;
  std::optional<FrameResult> frame_;  // the one shown
  DisplayTexture texture_a_, texture_b_, texture_difference_, texture_causes_, texture_step_;

  GLFWwindow* window_ = nullptr;
  glm::ivec2 window_size_{1600, 900};
  ViewMode mode_ = ViewMode::side_by_side;
  ImageViewport viewport_;
  bool fit_pending_ = true;
  bool blink_b_held_ = false, blink_auto_ = false;
  float blink_hz_ = 2.0f;
  float wipe_ = 0.5f;  // the split, as a fraction of the image's width
  // Dragging: which button, where it began, the last point.
  int drag_button_ = -1;
  bool dragging_wipe_ = false;
  glm::vec2 drag_start_{0.0f}, last_cursor_{0.0f};
  bool drag_moved_ = false;

  std::optional<glm::ivec2> inspected_;
  bool pinned_ = false;
  std::optional<TraceResult> trace_;
  bool trace_wanted_ = false;   // the inspected pixel, the frame or the step changed: trace again
  bool trace_pending_ = false;  // a trace is on the worker
  TraceResult trace_asked_;     // what it was asked for: its generation, pixel and step
  PipelineRules trace_rules_;   // the rules the traced side drew with

  std::optional<ExplainOutcome> explain_;
  bool explain_running_ = false;
  int explain_step_ = 0;  // 0: the live view; k: step k's A against B; start_step: the start
  PreparedSide explain_sides_[2];  // what explain drew A and B from (the notes' rules, GL's)
  Measure explain_measure_ = Measure::abs;  // what the Explain tab ranks the rules by

  PredictGame predict_;
  bool predict_waits_for_explain_ = false;

  ControlWidths widths_;
  std::string tab_wanted_;  // a tab to select on the next frame (the script's `tab`)

  struct WorstSearch {
    int views = 0, done = 0, seed = 1;
    std::size_t best_differing = 0;
    Camera best_camera;
    glm::vec3 best_target{0.0f};
    std::uint64_t waiting_for = 0;
  };
  std::optional<WorstSearch> worst_;
  int worst_views_ = 50;  // how many views the search tries

  std::string save_folder_;
  std::string message_;  // the last save's or error's line, under the controls

  // The script, and the frame times it measures.
  std::vector<ScriptCommand> script_;
  std::size_t script_next_ = 0;
  int orbit_steps_left_ = 0;
  glm::vec2 orbit_step_{0.0f};
  int frames_since_settled_ = 0;
  std::string screenshot_path_;  // taken after the next frame is drawn
  std::chrono::steady_clock::time_point script_sleep_until_{};  // `sleep`: real input only
  std::vector<double> frame_ms_;    // each frame, from the change to its picture
  std::vector<double> side_ms_[3];  // of which drawing A, drawing B, comparing
  int exit_code_ = 0;
};

}  // namespace pipediff
