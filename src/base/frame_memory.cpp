// glibc's malloc tunables for frame-sized blocks.
#include "base/frame_memory.h"

#include <malloc.h>

namespace pipediff {

void keep_freed_frames_for_reuse() {
  // Blocks below 32 MiB (glibc's largest threshold; a 3840x2160 buffer is just under it) come
  // from the heap, and the heap keeps up to 1 GiB free at its top.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace pipediff
