// The parts of a GL frame, timed.
#include "platform/frame_timer.h"

#include <cstdio>

namespace pipediff {

void FrameTimer::lap(const char* part) {
  const Clock::time_point now = Clock::now();
  parts_.emplace_back(part, std::chrono::duration<double, std::milli>(now - last_).count());
  last_ = now;
}

void FrameTimer::draw(const GlFunctions& gl, const char* part) {
  gl.Finish();
  lap(part);
}

std::string FrameTimer::line(std::string_view pipeline) const {
  std::string text(pipeline);
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    char part[64];
    std::snprintf(part, sizeof part, "%s %s %.1f ms", i ? "," : ":", parts_[i].first,
                  parts_[i].second);
    text += part;
  }
  return text;
}

}  // namespace pipediff
