// Frame buffers are tens of megabytes (12 bytes a pixel: 24 MiB at 1920x1080, 95 MiB at
// 3840x2160). glibc hands blocks that large out of fresh mmap()s and gives them back on free, so
// every frame, drawn or read back from GL, would fault in and zero its pages again: thousands of
// page faults a frame. Called first thing in main(): freed frames stay in the heap for the next
// (up to 4K frames; larger ones still come and go by mmap).
#pragma once

namespace pipediff {

void keep_freed_frames_for_reuse();

}  // namespace pipediff
