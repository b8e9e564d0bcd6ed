// The window's loop, its input handlers, its state changes and its script. The Dear ImGui
// panels are in view_panels.cpp, the pictures in view_pictures.cpp.
#include "view/view_app.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "compare/diff_pictures.h"
#include "pipeline/capabilities.h"
#include "pipeline/primitive_ids.h"
#include "scene/camera.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"
#include "session/diff_folder.h"
#include "session/view_scene.h"
#include "sweep/random_view.h"

namespace pipediff {
namespace {

constexpr float orbit_degrees_per_pixel = 0.5f;
constexpr float key_orbit_degrees = 5.0f;
constexpr float dolly_step = 0.9f;

std::string glfw_error;
void remember_glfw_error(int, const char* description) { glfw_error = description; }

ViewApp& app_of(GLFWwindow* window) {
  return *static_cast<ViewApp*>(glfwGetWindowUserPointer(window));
}

// GLFW's callbacks, installed before Dear ImGui's (which call them after their own): the
// picture's handlers see what Dear ImGui's panels do not take.
void cursor_callback(GLFWwindow* window, double x, double y) {
  app_of(window).on_cursor({float(x), float(y)});
}
void button_callback(GLFWwindow* window, int button, int action, int mods) {
  if (action == GLFW_PRESS && ImGui::GetIO().WantCaptureMouse) return;
  app_of(window).on_button(button, action == GLFW_PRESS, mods);
}
void scroll_callback(GLFWwindow* window, double, double dy) {
  if (ImGui::GetIO().WantCaptureMouse) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  app_of(window).on_cursor({float(x), float(y)});
  app_of(window).on_scroll(float(dy), 0);
}
void key_callback(GLFWwindow* window, int key, int, int action, int mods) {
  if (ImGui::GetIO().WantCaptureKeyboard) return;            // typing into a field
  app_of(window).on_key(key, action != GLFW_RELEASE, mods);  // a held key repeats its press
}

Shading shading_named(const std::string& name, const std::string& where) {
  Shading shading;
  if (!pipediff::shading_named(name, shading))
    throw InputError(where + ": " + unknown_shading(name));
  return shading;
}

void parse_window_size(const std::string& text, glm::ivec2& size) {
  // A window's size is written as an image's, with bounds of its own.
  ImageSize window;
  if (!image_size_problem(text, window).empty() || window.width < 320 || window.height < 240 ||
      window.width > 8192 || window.height > 8192) {
    throw InputError("--window: '" + text + "' is not WIDTHxHEIGHT from 320x240 to 8192x8192");
  }
  size = {window.width, window.height};
}

// The q-quantile by the nearest rank: the smallest value with at least q of them at or below.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * double(v.size()));
  return v[std::size_t(std::clamp(rank, 1.0, double(v.size()))) - 1];
}

nlohmann::json setup_json(const SetupCounts& c) {
  return {{"scene_loads", c.scene_loads},
          {"contexts", c.contexts},
          {"programs", c.programs},
          {"geometry_builds", c.geometry_builds},
          {"texture_uploads", c.texture_uploads},
          {"framebuffers", c.framebuffers},
          {"frames", c.frames}};
}

}  // namespace

ViewApp::ViewApp(const ViewOptions& options)
    : options_(options), camera_(Camera{}, glm::vec3(0.0f)) {
  policy_ = make_policy(options.policy);
  for (int s = 0; s < 2; ++s) {
    RenderOptions side = options.render;
    side.pipeline = s == 0 ? options.a : options.b;
    const std::string& rules = s == 0 ? options.a_rules : options.b_rules;
    const std::string& context = s == 0 ? options.a_context : options.b_context;
    if (!rules.empty()) side.rules = rules;
    if (!context.empty()) side.context = context;
    check_render_options(side);
    const RuleRequest fitted = fit_rules(side.rules, find_pipeline(side.pipeline));
    sides_[s] = {side.pipeline, side.context, fitted.rules, fitted.kept, side.rules};
  }
  parse_window_size(options.window, window_size_);
  if (!options.script.empty()) script_ = load_script(options.script);
  scene_ = load_render_scene(options.render);
  centre_ = scene_stats(scene_).bounds.centre();
  camera_ = OrbitCamera(scene_.camera, OrbitCamera::look_at_point(scene_.camera, centre_));
  // The request the command line would make, checked here so that bad options fail at once.
  RenderOptions first = options.render;
  first.pipeline = sides_[0].pipeline;
  first.context = sides_[0].context;
  const PreparedSide prepared = prepare_side(first, scene_);
  shading_ = prepared.request.shading;
  width_ = prepared.request.width;
  height_ = prepared.request.height;
  wireframe_ = prepared.request.wireframe;
  shadows_ = prepared.request.shadows;
  for (int s = 0; s < 2; ++s) {
    const std::vector<std::string> refused =
        refusals(find_pipeline(sides_[s].pipeline), prepare(s).request);
    if (!refused.empty()) throw InputError(refused.front());
  }
  save_folder_ = options.out;
}

ViewApp::~ViewApp() {
  worker_.reset();  // joins the worker before the scene it draws goes
  if (window_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
}

PreparedSide ViewApp::prepare(int s) const {
  PreparedSide side;
  side.pipeline = &find_pipeline(sides_[s].pipeline);
  side.renderer.context = sides_[s].context;
  side.request = request_from_scene(scene_);
  side.request.rules = sides_[s].rules;
  side.request.shading = shading_;
  side.request.width = width_;
  side.request.height = height_;
  side.request.wireframe = wireframe_;
  side.request.shadows = side.pipeline->shadows ? shadows_ : Shadows{};
  side.kept_rules = sides_[s].kept;
  return side;
}

// ---- The loop.

int ViewApp::run() {
  glfwSetErrorCallback(remember_glfw_error);
  if (!glfwInit()) {
    throw InputError("no display: GLFW cannot open a window (" + glfw_error +
                     "); run pipediff-view on a desktop, or under xvfb-run");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  window_ = glfwCreateWindow(window_size_.x, window_size_.y, "pipediff-view", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw InputError("no OpenGL 3.3 for the window (" + glfw_error +
                     "); pipediff render and diff need no window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(script_.empty() ? 1 : 0);  // a script measures frames, not the display's rate
  glfwSetWindowUserPointer(window_, this);
  glfwSetCursorPosCallback(window_, cursor_callback);
  glfwSetMouseButtonCallback(window_, button_callback);
  glfwSetScrollCallback(window_, scroll_callback);
  glfwSetKeyCallback(window_, key_callback);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left behind
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  update_widths();

  worker_ = std::make_unique<FrameWorker>(scene_, [] { glfwPostEmptyEvent(); });
  request_frame();

  const bool scripted = !script_.empty();
  while (!glfwWindowShouldClose(window_)) {
    // The window is drawn by llvmpipe too, on the same two cores as the pipelines: it is
    // drawn again only when something happened (an input, a result: the worker posts an empty
    // event), and otherwise a few times a second for the busy indicator and blinking. A script
    // goes on at once when the picture it waits for is there.
    const bool animate = worker_->progress().busy || blink_auto_;
    if (scripted && settled() && std::chrono::steady_clock::now() >= script_sleep_until_) {
      glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(animate ? 0.1 : 0.5);
    }
    glfwGetFramebufferSize(window_, &window_size_.x, &window_size_.y);
    take_results();
    if (scripted) script_tick();
    draw_interface();
    if (!screenshot_path_.empty()) {
      message_ = save_screenshot(screenshot_path_);
      screenshot_path_.clear();
    }
    glfwSwapBuffers(window_);
  }
  return exit_code_;
}

void ViewApp::take_results() {
  if (auto result = worker_->take_frame()) {
    const auto asked = asked_at_.find(result->generation);
    if (asked != asked_at_.end()) {
      frame_ms_.push_back(std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - asked->second)
                              .count());
      side_ms_[0].push_back(result->a_ms);
      side_ms_[1].push_back(result->b_ms);
      side_ms_[2].push_back(result->compare_ms);
      asked_at_.erase(asked_at_.begin(), std::next(asked));
    }
    if (!result->error.empty()) {
      fail("cannot draw: " + result->error);
      return;
    }
    if (worst_ && result->generation == worst_->waiting_for) {
      if (worst_->done == 0 || result->figures.pixels_differing > worst_->best_differing) {
        worst_->best_differing = result->figures.pixels_differing;
        worst_->best_camera = camera_.camera();
        worst_->best_target = camera_.target();
      }
      if (++worst_->done < worst_->views) {
        start_worst_view(0);  // the next view
      } else {
        camera_.place(worst_->best_camera, worst_->best_target);
        message_ = "worst of " + std::to_string(worst_->views) +
                   " views: " + std::to_string(worst_->best_differing) + " pixels differ";
        worst_.reset();
        request_frame();
      }
    }
    frame_ = std::move(*result);
    // explain's steps belong to the view they were drawn for, and so does a round of predict;
    // a pixel to the size it lay in.
    if (explain_ && explain_->generation < frame_->generation) {
      explain_.reset();
      if (predict_.open()) message_ = "the view changed: predict's round is over unscored";
      predict_.abandon();
    }
    if (inspected_ && (inspected_->x >= frame_->a.width || inspected_->y >= frame_->a.height)) {
      inspected_.reset();
      pinned_ = false;
    }
    show_step(0);  // the live pictures onto the textures
    if (fit_pending_) {
      viewport_ = fit_viewport(mode_, picture_area(), width_, height_);
      fit_pending_ = false;
    }
    frames_since_settled_ = 0;
    if (inspected_) trace_wanted_ = true;
  }
  if (trace_wanted_ && frame_ && frame_->generation == generation_ && inspected_ &&
      !worker_->progress().busy) {
    request_trace();
    trace_wanted_ = false;
  }
  if (auto trace = worker_->take_trace()) {
    // An older trace can finish after a newer was asked for: only the one asked for ends the wait.
    const bool asked = trace->generation == trace_asked_.generation && trace->x == trace_asked_.x &&
                       trace->y == trace_asked_.y && trace->step == trace_asked_.step;
    trace_ = std::move(*trace);
    if (asked) trace_pending_ = false;
  }
  if (auto explained = worker_->take_explain()) {
    explain_ = std::move(*explained);
    explain_running_ = false;
    if (!explain_->error.empty()) message_ = "explain: " + explain_->error;
    if (predict_waits_for_explain_) {
      predict_waits_for_explain_ = false;
      const std::string why =
          explain_->result ? start_predict() : "predict: explain did not finish";
      if (!why.empty()) fail(why);
    }
  }
}

void ViewApp::fail(const std::string& why) {
  message_ = why;
  if (script_.empty()) return;
  std::fprintf(stderr, "pipediff-view: error: %s\n", why.c_str());
  exit_code_ = 2;
  glfwSetWindowShouldClose(window_, 1);
}

// The side a trace follows: the first that cpu-raster draws (it alone can trace), or -1. explain
// draws with the same pipelines, so a step's trace is taken on the same side.
int ViewApp::traced_side() const {
  for (int s = 0; s < 2; ++s) {
    if (sides_[s].pipeline == "cpu-raster") return s;
  }
  return -1;
}

// Traces the pixel with the rules of the comparison shown: a step's trace is drawn with that
// step's rules, as its A frame was (show_step keeps explain_step_ 0 without explain).
void ViewApp::request_trace() {
  const int s = traced_side();
  if (s < 0) return;
  PreparedSide side = explain_step_ != 0 ? explain_sides_[s] : prepare(s);
  const ShownView view = shown();
  side.request.rules = s == 0 ? view.a_rules : view.b_rules;
  trace_rules_ = side.request.rules;
  const glm::ivec2 p = *inspected_;
  trace_asked_ = TraceResult{generation_, p.x, p.y, explain_step_, std::nullopt, {}};
  worker_->submit(TraceJob{generation_, camera_.camera(), side, p.x, p.y, explain_step_});
  trace_pending_ = true;
}

// ---- Requests to the worker.

void ViewApp::request_frame() {
  side_error_.clear();
  const PreparedSide a = prepare(0), b = prepare(1);
  for (const PreparedSide* side : {&a, &b}) {
    const std::vector<std::string> refused = refusals(*side->pipeline, side->request);
    if (!refused.empty() && side_error_.empty()) side_error_ = refused.front();
  }
  if (!side_error_.empty()) return;
  ++generation_;
  asked_at_[generation_] = std::chrono::steady_clock::now();
  trace_.reset();
  worker_->submit(FrameJob{generation_, camera_.camera(), a, b, policy_});
}

void ViewApp::request_explain() {
  if (!worker_) return;
  // explain switches A from the notes' rules to GL's against B with GL's, as `pipediff explain`.
  PreparedSide a = prepare(0), b = prepare(1);
  a.request.rules = fit_rules("notes", *a.pipeline).rules;
  b.request.rules = fit_rules("gl", *b.pipeline).rules;
  explain_sides_[0] = a;
  explain_sides_[1] = b;
  explain_running_ = true;
  explain_.reset();
  predict_.abandon();
  show_step(0);
  worker_->submit(ExplainJob{generation_, camera_.camera(), a, b});
}

void ViewApp::start_worst_view(int views) {
  if (views > 0) worst_ = WorstSearch{views, 0, 1, 0, {}, {}, 0};
  // The sweep's view generator, for the camera only: the scene keeps its lights and size.
  CaseLimits limits;
  limits.frame = scene_stats(scene_).bounds;
  const SweepCase view = random_case(std::uint64_t(worst_->seed), worst_->done, limits);
  Camera camera = camera_.camera();
  camera.position = view.position;
  camera.focal_length = view.focal_length;
  camera.plane_height = view.plane_height;  // the same field of view, at the window's size
  look_at(camera, view.look_at);
  camera_.place(camera, view.look_at);
  request_frame();
  worst_->waiting_for = generation_;
}

// ---- State changes.

void ViewApp::set_mode(ViewMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  viewport_ = fit_viewport(mode_, picture_area(), width_, height_);
}

// The rules as they are where the new pipeline follows them, else its own (as a preset). What
// else the view asks of it (its shading, wireframe) it must draw as it is: the window changes
// nothing behind the student's back, and refuses in the command line's words.
std::string ViewApp::pipeline_refusal(int side, const std::string& pipeline) const {
  const PipelineCapabilities& p = find_pipeline(pipeline);
  RenderRequest request = prepare(side).request;
  request.rules = fit_rules(RuleSpec{sides_[side].rules, {}}, p).rules;
  request.shadows = p.shadows ? shadows_ : Shadows{};
  const std::vector<std::string> refused = refusals(p, request);
  return refused.empty() ? std::string() : refused.front();
}

void ViewApp::set_pipeline(int side, const std::string& pipeline) {
  if (const std::string why = pipeline_refusal(side, pipeline); !why.empty()) {
    throw InputError(why);
  }
  const RuleRequest fitted = fit_rules(RuleSpec{sides_[side].rules, {}}, find_pipeline(pipeline));
  sides_[side].pipeline = pipeline;
  sides_[side].rules = fitted.rules;
  sides_[side].kept = fitted.kept;
  if (!fitted.kept.empty()) {
    message_ = std::string(side_letters[side]) + ": " + pipeline + " keeps " + fitted.kept.front();
  }
  request_frame();
}

void ViewApp::set_context(int side, const std::string& context) {
  check_renderer_options({context});
  sides_[side].context = context;
  request_frame();
}

void ViewApp::set_rule(int side, RuleId rule, int value) {
  for (int s = 0; s < 2; ++s) {
    if (side >= 0 && s != side) continue;
    if (!find_pipeline(sides_[s].pipeline).rules.follows(rule, value)) {
      throw InputError(sides_[s].pipeline + " cannot follow " + describe(rule).setting(value));
    }
    set_rule_value(sides_[s].rules, rule, value);
    sides_[s].asked = rule_spec(sides_[s].rules);
  }
  request_frame();
}

void ViewApp::apply_preset(const std::string& preset) {
  for (SideChoice& side : sides_) {
    const RuleRequest fitted = fit_rules(preset, find_pipeline(side.pipeline));
    side.rules = fitted.rules;
    side.kept = fitted.kept;
    side.asked = preset;
  }
  request_frame();
}

void ViewApp::set_shading(Shading shading) {
  // Both sides draw it, or neither changes: the command line's words say which cannot.
  for (int s = 0; s < 2; ++s) {
    PreparedSide side = prepare(s);
    if (side.pipeline->can_shade(shading)) continue;
    side.request.shading = shading;
    throw InputError(refusals(*side.pipeline, side.request).front());
  }
  shading_ = shading;
  request_frame();
}

void ViewApp::set_size(int width, int height) {
  check_image_size(width, height, "size");
  width_ = width;
  height_ = height;
  fit_pending_ = true;
  update_widths();  // explain's figures may have more digits
  request_frame();
}

void ViewApp::move_inspector(glm::ivec2 pixel, bool pin) {
  if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width_ || pixel.y >= height_) return;
  if (pinned_ && !pin) return;
  if (inspected_ != pixel) {
    inspected_ = pixel;
    trace_.reset();
    trace_wanted_ = true;
  }
  if (pin) pinned_ = true;
}

// ---- Input.

// Left of the side panel, above the status bar, with room for the titles and the keys.
Rect ViewApp::picture_area() const {
  return {0.0f, title_band, std::max(1.0f, float(window_size_.x) - widths_.side_panel),
          std::max(1.0f, float(window_size_.y) - status_bar_height - title_band - key_band)};
}

std::vector<PanelPlace> ViewApp::panels() const {
  const bool b = blink_b_held_ || (blink_auto_ && std::fmod(glfwGetTime() * blink_hz_, 1.0) >= 0.5);
  return layout_panels(mode_, picture_area(), viewport_, width_, height_, b);
}

void ViewApp::on_cursor(glm::vec2 p) {
  const glm::vec2 delta = p - last_cursor_;
  last_cursor_ = p;
  if (drag_button_ >= 0) {
    if (glm::length(p - drag_start_) >= 3.0f) drag_moved_ = true;
    if (dragging_wipe_) {
      const Rect r = panels().front().rect;
      wipe_ = std::clamp((p.x - r.x) / r.width, 0.0f, 1.0f);
      return;
    }
    if (drag_button_ == GLFW_MOUSE_BUTTON_LEFT) {
      camera_.orbit(glm::radians(-delta.x * orbit_degrees_per_pixel),
                    glm::radians(delta.y * orbit_degrees_per_pixel));
      request_frame();
    } else if (drag_button_ == GLFW_MOUSE_BUTTON_RIGHT) {
      // The scene follows the pointer: one window pixel is this many world units at the target.
      const Camera& c = camera_.camera();
      const float unit =
          camera_.distance() * c.plane_height / (c.focal_length * float(height_) * viewport_.zoom);
      camera_.pan(-delta.x * unit, delta.y * unit);
      request_frame();
    } else if (drag_button_ == GLFW_MOUSE_BUTTON_MIDDLE) {
      viewport_.offset += delta;
    }
    return;
  }
  if (const auto pixel = pixel_at(panels(), p, viewport_.zoom)) move_inspector(*pixel, false);
}

void ViewApp::on_button(int button, bool pressed, int mods) {
  if (!pressed) {
    if (button == drag_button_ && button == GLFW_MOUSE_BUTTON_LEFT && !drag_moved_ &&
        !dragging_wipe_) {
      // A click pins the inspector there, or lets it go.
      if (const auto pixel = pixel_at(panels(), last_cursor_, viewport_.zoom)) {
        if (pinned_ && inspected_ == *pixel) {
          pinned_ = false;
        } else {
          pinned_ = false;
          move_inspector(*pixel, true);
        }
      }
    }
    if (button == drag_button_) drag_button_ = -1;
    dragging_wipe_ = false;
    return;
  }
  if (!picture_area().contains(last_cursor_)) return;
  drag_button_ = (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_CONTROL))
                     ? GLFW_MOUSE_BUTTON_MIDDLE  // ctrl-drag pans the picture, as the middle one
                     : button;
  drag_start_ = last_cursor_;
  drag_moved_ = false;
  if (mode_ == ViewMode::wipe && button == GLFW_MOUSE_BUTTON_LEFT) {
    const Rect r = panels().front().rect;
    dragging_wipe_ = std::abs(last_cursor_.x - (r.x + wipe_ * r.width)) <= 6.0f;
  }
}

void ViewApp::on_scroll(float steps, int mods) {
  if (mods & GLFW_MOD_CONTROL) {
    camera_.dolly(std::pow(dolly_step, steps));
    request_frame();
    return;
  }
  zoom_about(viewport_, std::pow(1.25f, steps), last_cursor_, picture_area(), width_);
}

void ViewApp::on_key(int key, bool pressed, int mods) {
  if (key == GLFW_KEY_SPACE) {
    blink_b_held_ = pressed;
    return;
  }
  if (!pressed) return;
  const bool shift = mods & GLFW_MOD_SHIFT, control = mods & GLFW_MOD_CONTROL;
  auto arrow = [&](int dx, int dy) {
    if (shift) {
      camera_.orbit(glm::radians(-float(dx) * key_orbit_degrees),
                    glm::radians(float(dy) * key_orbit_degrees));
      request_frame();
    } else if (control) {
      const float unit = camera_.distance() * 0.05f;
      camera_.pan(float(dx) * unit, -float(dy) * unit);
      request_frame();
    } else {
      const glm::ivec2 from = inspected_.value_or(glm::ivec2(width_ / 2, height_ / 2));
      move_inspector(from + glm::ivec2(dx, dy), true);
    }
  };
  switch (key) {
    case GLFW_KEY_S: set_mode(ViewMode::side_by_side); break;
    case GLFW_KEY_A: set_mode(ViewMode::a); break;
    case GLFW_KEY_B: set_mode(ViewMode::b); break;
    case GLFW_KEY_D: set_mode(ViewMode::difference); break;
    case GLFW_KEY_M: set_mode(ViewMode::causes); break;
    case GLFW_KEY_K: set_mode(ViewMode::blink); break;
    case GLFW_KEY_W: set_mode(ViewMode::wipe); break;
    case GLFW_KEY_T: blink_auto_ = !blink_auto_; break;
    case GLFW_KEY_LEFT: arrow(-1, 0); break;
    case GLFW_KEY_RIGHT: arrow(1, 0); break;
    case GLFW_KEY_UP: arrow(0, -1); break;
    case GLFW_KEY_DOWN: arrow(0, 1); break;
    case GLFW_KEY_PAGE_UP:
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      camera_.dolly(dolly_step);
      request_frame();
      break;
    case GLFW_KEY_PAGE_DOWN:
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      camera_.dolly(1.0f / dolly_step);
      request_frame();
      break;
    case GLFW_KEY_HOME:
    case GLFW_KEY_R:
      camera_.reset();
      request_frame();
      break;
    case GLFW_KEY_F: viewport_ = fit_viewport(mode_, picture_area(), width_, height_); break;
    case GLFW_KEY_1: {
      const Rect area = picture_area();
      zoom_about(viewport_, 1.0f / viewport_.zoom,
                 {area.x + area.width / 2, area.y + area.height / 2}, area, width_);
      break;
    }
    case GLFW_KEY_G:  // the first pixel with the largest difference, pinned
      if (frame_) {
        pinned_ = false;
        move_inspector({frame_->figures.worst.x, frame_->figures.worst.y}, true);
      }
      break;
    case GLFW_KEY_E: request_explain(); break;
    case GLFW_KEY_P: {
      const std::string path = save_folder_ + "/screenshot.png";
      std::filesystem::create_directories(save_folder_);
      screenshot_path_ = path;
      break;
    }
    case GLFW_KEY_ESCAPE:  // lets the inspector go, until the pointer moves again
      pinned_ = false;
      inspected_.reset();
      break;
    case GLFW_KEY_Q:
      if (control) glfwSetWindowShouldClose(window_, 1);
      break;
    default: break;
  }
}

// ---- Saving.

std::string ViewApp::diff_command(const std::string& scene_path, const std::string& out) const {
  std::string command = "pipediff diff --scene " + scene_path;
  for (int s = 0; s < 2; ++s) {
    const char* letter = s == 0 ? "a" : "b";
    command += std::string(" --") + letter + " " + sides_[s].pipeline;
    command += std::string(" --") + letter + "-rules " + rule_spec(sides_[s].rules);
    if (find_pipeline(sides_[s].pipeline).gl_context && sides_[s].context != "egl") {
      command += std::string(" --") + letter + "-context " + sides_[s].context;
    }
  }
  if (wireframe_) command += " --wireframe";
  if (shadows_.enabled) {
    command += shadows_.samples > 0 ? " --soft-shadows " + std::to_string(shadows_.samples)
                                    : std::string(" --shadows");
  }
  if (options_.policy.kind != "threshold") command += " --policy " + options_.policy.kind;
  if (policy_.tolerance) command += " --tolerance " + std::to_string(policy_.tolerance);
  if (policy_.max_fraction > 0)
    command += " --max-fraction " + std::to_string(policy_.max_fraction);
  return command + " --out " + out;
}

std::string ViewApp::save_scene(const std::string& path) {
  // What the scene file takes from the scene (its models come from the spec). Not a copy of
  // scene_: the worker writes that one's camera.
  Scene view;
  view.lights = scene_.lights;
  view.settings = scene_.settings;
  view.camera = camera_.camera();
  write_output_file(path, scene_json_for_view(options_.render.scene, view, prepare(0).request));
  return "wrote " + path;
}

std::string ViewApp::save_diff(const std::string& folder) {
  if (!frame_) return "nothing drawn yet";
  const std::string scene_path = folder + ".json";
  save_scene(scene_path);
  OutputFolder out(folder);
  const PreparedSide a = prepare(0), b = prepare(1);
  RenderOptions a_options = options_.render, b_options = options_.render;
  a_options.pipeline = sides_[0].pipeline;
  a_options.context = sides_[0].context;
  a_options.rules = rule_spec(sides_[0].rules);
  b_options.pipeline = sides_[1].pipeline;
  b_options.context = sides_[1].context;
  b_options.rules = rule_spec(sides_[1].rules);
  write_diff_folder(out, {a_options, a, frame_->a}, {b_options, b, frame_->b}, frame_->figures,
                    policy_, scene_path);
  out.commit();
  return "wrote " + folder + "/ and " + scene_path + "; again: " + diff_command(scene_path, folder);
}

std::string ViewApp::save_screenshot(const std::string& path) {
  Image shot(window_size_.x, window_size_.y);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  std::vector<Rgba8> rows(shot.pixels.size());
  glReadPixels(0, 0, shot.width, shot.height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < shot.height; ++y) {  // GL's rows start at the bottom
    std::copy_n(rows.begin() + std::ptrdiff_t(shot.height - 1 - y) * shot.width, shot.width,
                shot.pixels.begin() + std::ptrdiff_t(y) * shot.width);
  }
  for (Rgba8& p : shot.pixels) p.a = 255;
  save_png(path, shot);
  nlohmann::json places = nlohmann::json::array();
  static const char* names[] = {"a", "b", "difference", "causes", "wipe"};
  for (const PanelPlace& p : panels()) {
    places.push_back({{"content", names[int(p.content)]},
                      {"x", p.rect.x},
                      {"y", p.rect.y},
                      {"width", p.rect.width},
                      {"height", p.rect.height}});
  }
  const nlohmann::json layout = {{"window", {shot.width, shot.height}},
                                 {"zoom", viewport_.zoom},
                                 {"image", {width_, height_}},
                                 {"panels", places},
                                 {"controls", controls_json()}};
  write_output_file(path + ".json", layout.dump(2) + "\n");
  return "wrote " + path;
}

// ---- The script.

bool ViewApp::settled() const {
  if (worst_ || explain_running_ || trace_wanted_ || trace_pending_ || predict_waits_for_explain_)
    return false;
  if (!side_error_.empty()) return true;
  return frame_ && frame_->generation == generation_ && !worker_->progress().busy;
}

void ViewApp::drag(int button, glm::vec2 delta) {
  const Rect area = picture_area();
  const glm::vec2 centre{area.x + area.width / 2, area.y + area.height / 2};
  on_cursor(centre);
  on_button(button, true, 0);
  on_cursor(centre + delta);
  on_button(button, false, 0);
}

void ViewApp::script_tick() {
  if (std::chrono::steady_clock::now() < script_sleep_until_ || !settled()) return;
  if (orbit_steps_left_ > 0) {
    // One move of a drag in progress; the button stays down between the moves.
    on_cursor(last_cursor_ + orbit_step_);
    if (--orbit_steps_left_ == 0) on_button(GLFW_MOUSE_BUTTON_LEFT, false, 0);
    return;
  }
  if (frames_since_settled_++ < 1) return;  // the settled picture is drawn once first
  if (script_next_ >= script_.size()) {
    glfwSetWindowShouldClose(window_, 1);
    return;
  }
  const ScriptCommand& command = script_[script_next_++];
  try {
    run_script_command(command);
  } catch (const InputError& e) {
    std::fprintf(stderr, "pipediff-view: error: %s:%d: %s\n", options_.script.c_str(), command.line,
                 e.what());
    exit_code_ = 2;
    glfwSetWindowShouldClose(window_, 1);
  }
}

// `set WHAT [VALUE]`: a pipeline, context, preset, shading, switch, size or rule of a side.
void ViewApp::run_set_command(const ScriptCommand& c) {
  auto on_off = [&](const std::string& word) {
    if (word != "on" && word != "off") throw InputError("'" + word + "': use on or off");
    return word == "on";
  };
  const std::string& what = c.args[0];
  const std::string value = c.args.size() > 1 ? c.args[1] : "";
  if ((what == "a" || what == "b") && !value.empty()) {
    set_pipeline(what == "a" ? 0 : 1, value);
  } else if (what == "context-a" || what == "context-b") {
    set_context(what == "context-a" ? 0 : 1, value);
  } else if (what == "preset") {
    if (value != "notes" && value != "gl") throw InputError("preset: use notes or gl");
    apply_preset(value);
  } else if (what == "shading") {
    set_shading(shading_named(value, "shading"));
  } else if (what == "wireframe") {
    wireframe_ = on_off(value);
    request_frame();
  } else if (what == "shadows") {
    shadows_.enabled = on_off(value);
    request_frame();
  } else if (what == "measure") {
    explain_measure_ = parse_measure(value);
  } else if (what == "size") {
    const ImageSize size = parse_image_size(value, "size");
    set_size(size.width, size.height);
  } else if (value.empty()) {
    // RULE=VALUE, a.RULE=VALUE or b.RULE=VALUE.
    int side = -1;
    std::string setting = what;
    if (setting.rfind("a.", 0) == 0 || setting.rfind("b.", 0) == 0) {
      side = setting[0] == 'a' ? 0 : 1;
      setting = setting.substr(2);
    }
    const RuleSpec spec = parse_rules(setting, "set " + what);
    for (const RuleDescriptor& rule : rule_descriptors()) {
      if (spec.named.test(bit(rule.id))) set_rule(side, rule.id, rule.get(spec.rules));
    }
  } else {
    throw InputError("set: unknown setting '" + what + "'");
  }
}

void ViewApp::run_script_command(const ScriptCommand& c) {
  const std::string& file = options_.script;
  auto number = [&](std::size_t i) { return script_number(file, c, i); };
  if (c.name == "orbit") {
    const int steps = c.args.size() > 2 ? std::max(1, int(number(2))) : 1;
    const Rect area = picture_area();
    on_cursor({area.x + area.width / 2, area.y + area.height / 2});
    on_button(GLFW_MOUSE_BUTTON_LEFT, true, 0);
    orbit_step_ = glm::vec2(float(number(0)), float(number(1))) / float(steps);
    orbit_steps_left_ = steps;
  } else if (c.name == "pan") {
    drag(GLFW_MOUSE_BUTTON_RIGHT, {float(number(0)), float(number(1))});
  } else if (c.name == "dolly") {
    camera_.dolly(float(number(0)));
    request_frame();
  } else if (c.name == "zoom") {
    const Rect area = picture_area();
    on_cursor({area.x + area.width / 2, area.y + area.height / 2});
    on_scroll(std::log(float(number(0))) / std::log(1.25f), 0);
  } else if (c.name == "reset") {
    on_key(GLFW_KEY_HOME, true, 0);
  } else if (c.name == "set") {
    run_set_command(c);
  } else if (c.name == "view") {
    for (int m = 0; m < int(std::size(view_mode_names)); ++m) {
      if (c.args[0] == view_mode_names[m]) {
        set_mode(ViewMode(m));
        return;
      }
    }
    throw InputError("view: unknown mode '" + c.args[0] +
                     "'; use side, a, b, diff, mask, blink or wipe");
  } else if (c.name == "hover" || c.name == "click") {
    const glm::ivec2 pixel{int(number(0)), int(number(1))};
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width_ || pixel.y >= height_) {
      throw InputError(c.name + ": pixel (" + c.args[0] + ", " + c.args[1] + ") is outside the " +
                       std::to_string(width_) + "x" + std::to_string(height_) + " picture");
    }
    if (c.name == "click") pinned_ = false;
    on_cursor(window_point_of(panels(), pixel, viewport_.zoom));
    if (c.name == "click") {
      on_button(GLFW_MOUSE_BUTTON_LEFT, true, 0);
      on_button(GLFW_MOUSE_BUTTON_LEFT, false, 0);
    }
  } else if (c.name == "key") {
    static const std::map<std::string, int> named = {
        {"left", GLFW_KEY_LEFT},      {"right", GLFW_KEY_RIGHT},
        {"up", GLFW_KEY_UP},          {"down", GLFW_KEY_DOWN},
        {"home", GLFW_KEY_HOME},      {"space", GLFW_KEY_SPACE},
        {"pageup", GLFW_KEY_PAGE_UP}, {"pagedown", GLFW_KEY_PAGE_DOWN},
        {"escape", GLFW_KEY_ESCAPE}};
    const std::string& name = c.args[0];
    int key = 0;
    if (const auto found = named.find(name); found != named.end()) {
      key = found->second;
    } else if (name.size() == 1 && std::isalnum((unsigned char)name[0])) {
      key = std::toupper((unsigned char)name[0]);  // GLFW's letter and digit keys are ASCII
    } else {
      throw InputError("key: unknown key '" + name + "'");
    }
    on_key(key, true, 0);
    if (key != GLFW_KEY_SPACE) on_key(key, false, 0);
  } else if (c.name == "explain") {
    request_explain();
  } else if (c.name == "step" && c.args[0] == "start") {
    if (!explain_ || !explain_->result) throw InputError("step: run 'explain' first");
    show_step(start_step);
  } else if (c.name == "step") {
    const int step = int(number(0));
    if (!explain_ || !explain_->result || step < 0 || step > int(explain_->result->steps.size())) {
      throw InputError("step: run 'explain' first, then give 0 to the number of its steps");
    }
    if (step > 0 && explain_->result->steps[step - 1].skipped) {
      throw InputError("step " + std::to_string(step) + " (" +
                       explain_->result->steps[step - 1].setting +
                       ") was skipped: " + explain_->result->steps[step - 1].skip_reason);
    }
    show_step(step);
  } else if (c.name == "predict" || c.name == "answer" || c.name == "reveal") {
    run_predict_command(c);
  } else if (c.name == "tab") {
    const auto known = [&](const char* tab) { return c.args[0] == tab; };
    if (std::none_of(std::begin(view_tabs), std::end(view_tabs), known)) {
      throw InputError("tab: unknown tab '" + c.args[0] +
                       "'; use inspector, controls, explain, predict, save or keys");
    }
    tab_wanted_ = c.args[0];
  } else if (c.name == "worst") {
    start_worst_view(std::max(1, int(number(0))));
  } else if (c.name == "screenshot") {
    screenshot_path_ = c.args[0];
  } else if (c.name == "inspect") {
    write_output_file(c.args[0], inspector_json());
  } else if (c.name == "figures") {
    write_output_file(c.args[0], figures_json());
  } else if (c.name == "save-scene") {
    std::printf("%s\n", save_scene(c.args[0]).c_str());
  } else if (c.name == "save-diff") {
    std::printf("%s\n", save_diff(c.args[0]).c_str());
  } else if (c.name == "stats") {
    // Frame times: from the change that asked for a frame to its picture on the window; the
    // first frame (contexts made, programs compiled) is left out.
    auto after_first = [](const std::vector<double>& all) {
      return std::vector<double>(all.begin() + std::min<std::size_t>(1, all.size()), all.end());
    };
    const std::vector<double> times = after_first(frame_ms_);
    const double median = quantile(times, 0.5), p95 = quantile(times, 0.95);
    const nlohmann::json stats = {{"frames", times.size()},
                                  {"median_ms", median},
                                  {"p95_ms", p95},
                                  {"frames_per_second", median > 0 ? 1000.0 / median : 0.0},
                                  {"median_a_ms", quantile(after_first(side_ms_[0]), 0.5)},
                                  {"median_b_ms", quantile(after_first(side_ms_[1]), 0.5)},
                                  {"median_compare_ms", quantile(after_first(side_ms_[2]), 0.5)},
                                  {"dropped", worker_->frames_dropped()},
                                  {"a_setup", setup_json(frame_ ? frame_->a_setup : SetupCounts{})},
                                  {"b_setup", setup_json(frame_ ? frame_->b_setup : SetupCounts{})},
                                  {"size", {width_, height_}},
                                  {"a", sides_[0].pipeline},
                                  {"b", sides_[1].pipeline}};
    write_output_file(c.args[0], stats.dump(2) + "\n");
    std::printf(
        "frames %zu: median %.1f ms, 95th percentile %.1f ms, %.1f updated frames a second\n",
        times.size(), median, p95, median > 0 ? 1000.0 / median : 0.0);
  } else if (c.name == "sleep") {
    script_sleep_until_ =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(long(number(0)));
  } else if (c.name == "quit") {
    glfwSetWindowShouldClose(window_, 1);
  }
}

}  // namespace pipediff
