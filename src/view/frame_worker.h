// The window's renderers on a thread of their own: the GL pipelines' contexts (egl or osmesa,
// as the command line's) are made current there and nowhere else, so the window's own GL
// context only displays. Jobs replace jobs: a frame asked for while another renders makes the
// older one stale, and it is dropped between its steps; traces and explains wait for frames.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "compare/compare.h"
#include "image/image.h"
#include "pipeline/pixel_trace.h"
#include "scene/scene.h"
#include "session/explain.h"
#include "session/render_options.h"

namespace pipediff {

// What to draw: both sides under one camera, compared under one policy.
struct FrameJob {
  std::uint64_t generation = 0;  // rises with every change the window makes
  Camera camera;
  PreparedSide a, b;
  ComparePolicy policy;
};

struct FrameResult {
  std::uint64_t generation = 0;
  Frame a, b;
  CompareResult figures;
  Image error_map, cause_map;  // diff_pictures.h, pixel for pixel over A and B
  double a_ms = 0, b_ms = 0, compare_ms = 0;
  // What each side's renderer has set up in its life: a moved camera re-renders, nothing more.
  SetupCounts a_setup, b_setup;
  std::string error;  // why nothing was drawn (an InputError's message); the rest is empty
};

// One pixel of a CPU side, traced (pixel_trace.h), under the camera of `generation`, with the
// rules of the comparison the window shows (`step`: the live view's, or one of explain's).
struct TraceJob {
  std::uint64_t generation = 0;
  Camera camera;
  PreparedSide side;
  int x = 0, y = 0;
  int step = 0;
};

struct TraceResult {
  std::uint64_t generation = 0;
  int x = 0, y = 0;
  int step = 0;
  std::optional<PixelTrace> trace;
  std::string error;
};

// explain's steps (session/explain.h) for the current view.
struct ExplainJob {
  std::uint64_t generation = 0;
  Camera camera;
  PreparedSide a, b;
};

struct ExplainOutcome {
  std::uint64_t generation = 0;
  std::optional<ExplainResult> result;
  std::string error;
};

// What the worker is doing now, for the busy indicator.
struct WorkerProgress {
  bool busy = false;
  std::string what;  // "A: cpu-ray", "explain: step 3 of 12"
  int done = 0, total = 0;
  double seconds = 0;  // since the job began
};

class FrameWorker {
 public:
  // `wake` is called from the worker when a result is ready (glfwPostEmptyEvent).
  FrameWorker(Scene& scene, std::function<void()> wake);
  ~FrameWorker();
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;

  void submit(FrameJob job);
  void submit(TraceJob job);
  void submit(ExplainJob job);

  // The newest finished result of each kind, once.
  std::optional<FrameResult> take_frame();
  std::optional<TraceResult> take_trace();
  std::optional<ExplainOutcome> take_explain();

  WorkerProgress progress() const;
  // Frames drawn and frames dropped as stale, since the start.
  int frames_drawn() const { return frames_drawn_; }
  int frames_dropped() const { return frames_dropped_; }

 private:
  void run();
  void draw_frame(FrameJob job);
  void trace(TraceJob job);
  void explain(ExplainJob job);
  bool newer_frame_waiting() const { return frame_waiting_.load(); }
  void set_progress(std::string what, int done, int total);
  template <class Result>
  void publish(std::optional<Result>& slot, Result result);

  Scene& scene_;
  std::function<void()> wake_;
  // Made, used and destroyed on the worker thread (a GL renderer's last calls included): run()'s.
  Renderers* renderers_ = nullptr;

  mutable std::mutex mutex_;
  std::condition_variable wanted_;
  bool stopping_ = false;
  std::optional<FrameJob> frame_job_;
  std::optional<TraceJob> trace_job_;
  std::optional<ExplainJob> explain_job_;
  std::optional<FrameResult> frame_result_;
  std::optional<TraceResult> trace_result_;
  std::optional<ExplainOutcome> explain_result_;
  std::atomic<bool> frame_waiting_{false};
  WorkerProgress progress_;
  std::chrono::steady_clock::time_point job_start_;
  std::atomic<int> frames_drawn_{0}, frames_dropped_{0};
  std::thread thread_;  // last: starts after everything above exists
};

}  // namespace pipediff
