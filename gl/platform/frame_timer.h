// FrameTimer: where a GL frame's time goes, for the renderer's report (render --verbose): the
// parts it laps, such as set-up (framebuffer, geometry upload), programs (compiled on a first
// frame, otherwise their uniforms) and readback. draw() waits for GL with glFinish, which the
// readback would wait for anyway: llvmpipe rasterises there, on its threads, and generates a
// shader variant's code at its first draw.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "platform/gl_functions.h"

namespace pipediff {

class FrameTimer {
 public:
  FrameTimer() : last_(Clock::now()) {}

  // Ends the part begun at the last lap (or at construction) and names it.
  void lap(const char* part);
  // Waits for GL to finish what it was given, then laps `part`.
  void draw(const GlFunctions& gl, const char* part = "draw");
  // "gl-shader: set-up 3.1 ms, programs 0.2 ms, draw 20.4 ms, readback 4.0 ms"
  std::string line(std::string_view pipeline) const;

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_;
  std::vector<std::pair<const char*, double>> parts_;
};

}  // namespace pipediff
