// The worker's loop: frames first, then traces, then explains; each job checks between its
// renders whether a newer frame has made it stale.
#include "view/frame_worker.h"

#include <exception>

#include "base/error.h"
#include "compare/diff_pictures.h"

namespace pipediff {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

FrameWorker::FrameWorker(Scene& scene, std::function<void()> wake)
    : scene_(scene), wake_(std::move(wake)), thread_([this] { run(); }) {}

FrameWorker::~FrameWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wanted_.notify_all();
  thread_.join();
}

void FrameWorker::submit(FrameJob job) {
  {
    std::lock_guard lock(mutex_);
    frame_job_ = std::move(job);
    frame_waiting_ = true;
  }
  wanted_.notify_all();
}

void FrameWorker::submit(TraceJob job) {
  {
    std::lock_guard lock(mutex_);
    trace_job_ = std::move(job);
  }
  wanted_.notify_all();
}

void FrameWorker::submit(ExplainJob job) {
  {
    std::lock_guard lock(mutex_);
    explain_job_ = std::move(job);
  }
  wanted_.notify_all();
}

template <class Result>
std::optional<Result> take(std::mutex& mutex, std::optional<Result>& slot) {
  std::lock_guard lock(mutex);
  std::optional<Result> out = std::move(slot);
  slot.reset();
  return out;
}

std::optional<FrameResult> FrameWorker::take_frame() { return take(mutex_, frame_result_); }
std::optional<TraceResult> FrameWorker::take_trace() { return take(mutex_, trace_result_); }
std::optional<ExplainOutcome> FrameWorker::take_explain() { return take(mutex_, explain_result_); }

WorkerProgress FrameWorker::progress() const {
  std::lock_guard lock(mutex_);
  WorkerProgress p = progress_;
  if (p.busy) p.seconds = milliseconds_since(job_start_) / 1000.0;
  return p;
}

void FrameWorker::set_progress(std::string what, int done, int total) {
  std::lock_guard lock(mutex_);
  progress_ = {true, std::move(what), done, total, 0.0};
}

template <class Result>
void FrameWorker::publish(std::optional<Result>& slot, Result result) {
  {
    std::lock_guard lock(mutex_);
    slot = std::move(result);
  }
  if (wake_) wake_();
}

void FrameWorker::run() {
  Renderers renderers;
  renderers_ = &renderers;
  for (;;) {
    std::optional<FrameJob> frame;
    std::optional<TraceJob> trace_job;
    std::optional<ExplainJob> explain_job;
    {
      std::unique_lock lock(mutex_);
      progress_.busy = false;
      wanted_.wait(lock, [&] { return stopping_ || frame_job_ || trace_job_ || explain_job_; });
      if (stopping_) return;
      job_start_ = std::chrono::steady_clock::now();
      if (frame_job_) {
        frame = std::move(frame_job_);
        frame_job_.reset();
        frame_waiting_ = false;
      } else if (trace_job_) {
        trace_job = std::move(trace_job_);
        trace_job_.reset();
      } else {
        explain_job = std::move(explain_job_);
        explain_job_.reset();
      }
    }
    if (frame) draw_frame(std::move(*frame));
    if (trace_job) trace(std::move(*trace_job));
    if (explain_job) explain(std::move(*explain_job));
  }
}

void FrameWorker::draw_frame(FrameJob job) {
  FrameResult result;
  result.generation = job.generation;
  try {
    scene_.camera = job.camera;  // the renderers read the camera at every render
    // Looked up (made and loaded the first time) here, on the worker thread.
    Renderer& a = renderers_->for_side(job.a, scene_);
    Renderer& b = renderers_->for_side(job.b, scene_);
    auto timed = [](Renderer& renderer, const PreparedSide& side, double& ms) {
      const auto start = std::chrono::steady_clock::now();
      Frame frame = renderer.render(side.request);
      ms = milliseconds_since(start);
      return frame;
    };
    // Two renderers of which at most one draws through GL draw at once, the CPU one on a
    // thread of its own (GL contexts stay on this thread); else one after the other, and a
    // newer frame waiting after A makes B not worth drawing.
    const bool together = &a != &b && !(job.a.pipeline->gl_context && job.b.pipeline->gl_context);
    if (together) {
      set_progress("A: " + std::string(job.a.pipeline->pipeline) +
                       ", B: " + std::string(job.b.pipeline->pipeline),
                   0, 2);
      // The side that needs no GL goes to the second thread.
      const bool a_on_cpu = !job.a.pipeline->gl_context;
      auto draw_a = [&] { result.a = timed(a, job.a, result.a_ms); };
      auto draw_b = [&] { result.b = timed(b, job.b, result.b_ms); };
      std::exception_ptr cpu_error;
      std::thread cpu_side([&] {
        try {
          a_on_cpu ? draw_a() : draw_b();
        } catch (...) {
          cpu_error = std::current_exception();
        }
      });
      try {
        a_on_cpu ? draw_b() : draw_a();
      } catch (...) {
        cpu_side.join();
        throw;
      }
      cpu_side.join();
      if (cpu_error) std::rethrow_exception(cpu_error);
    } else {
      set_progress("A: " + std::string(job.a.pipeline->pipeline), 0, 3);
      result.a = timed(a, job.a, result.a_ms);
      if (newer_frame_waiting()) {
        ++frames_dropped_;
        return;
      }
      set_progress("B: " + std::string(job.b.pipeline->pipeline), 1, 3);
      result.b = timed(b, job.b, result.b_ms);
    }
    if (newer_frame_waiting()) {
      ++frames_dropped_;
      return;
    }
    set_progress("comparing", together ? 1 : 2, together ? 2 : 3);
    const auto start = std::chrono::steady_clock::now();
    if (result.a.width != result.b.width || result.a.height != result.b.height) {
      throw InputError("the two pipelines drew different sizes");
    }
    result.a_setup = a.setup_counts();
    result.b_setup = b.setup_counts();
    result.figures = compare(result.a, result.b, job.policy);
    result.error_map = error_map(result.figures);
    result.cause_map = cause_map_picture(result.figures);
    result.compare_ms = milliseconds_since(start);
  } catch (const std::exception& e) {
    result = FrameResult{};
    result.generation = job.generation;
    result.error = e.what();
  }
  ++frames_drawn_;
  publish(frame_result_, std::move(result));
}

void FrameWorker::trace(TraceJob job) {
  TraceResult result{job.generation, job.x, job.y, job.step, std::nullopt, {}};
  try {
    set_progress("tracing pixel", 0, 1);
    scene_.camera = job.camera;
    result.trace =
        renderers_->for_side(job.side, scene_).trace_pixel(job.side.request, job.x, job.y);
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  publish(trace_result_, std::move(result));
}

void FrameWorker::explain(ExplainJob job) {
  ExplainOutcome outcome{job.generation, std::nullopt, {}};
  try {
    scene_.camera = job.camera;
    outcome.result = explain_rules(
        scene_, *renderers_, job.a, job.b,
        [&](int done, int total, std::string_view what) {
          set_progress("explain: " + std::string(what), done, total);
        },
        &frame_waiting_);  // a newer frame cancels it: the camera has moved
    if (outcome.result->cancelled) outcome.result.reset();
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  publish(explain_result_, std::move(outcome));
}

}  // namespace pipediff
