// The comparer: one pass over both images' bytes (threads over bands of rows) gives the sums, the
// maxima, the error image, its histogram (and from it the counts), the worst pixel and the
// causes; a second, cheaper pass over the error image finds the densest window.
#include "compare/compare.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>

#include "base/error.h"

// The vectorised loops are also built for AVX2 and AVX-512 (x86-64-v3, v4) and picked at load
// time for the CPU at hand (GCC's function multi-versioning); elsewhere they are built once.
// Define PIPEDIFF_NO_VECTOR_CLONES to build and test the baseline loops alone.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(PIPEDIFF_NO_VECTOR_CLONES)
#define PIPEDIFF_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define PIPEDIFF_VECTOR_CLONES
#endif

namespace pipediff {
namespace {

// What the passes read: both sides' pixels and, for Frames with ids, both sides' primitives.
struct Sides {
  const Rgba8* a = nullptr;
  const Rgba8* b = nullptr;
  const std::uint32_t* id_a = nullptr;  // null when either side has no ids
  const std::uint32_t* id_b = nullptr;
  int width = 0, height = 0;
  std::size_t count() const { return std::size_t(width) * height; }
};

// Sums over one run of pixels. 32 bits are enough for up to max_segment pixels
// (4096 * 4 * 255^2 < 2^32), which keeps the vectorised accumulators narrow.
constexpr int max_segment = 4096;
struct SegmentSums {
  std::uint32_t sum = 0, sum_squares = 0;
  std::uint8_t max_abs[4] = {0, 0, 0, 0};
};

// The hot loop: straight-line integer code over n pixels that GCC and Clang vectorise, kept to
// what needs every pixel (the counts come from the histogram, which skips equal pixels).
// Differences stay in 8-bit lanes (max - min) wherever they can, so a vector holds the most.
template <bool with_alpha>
PIPEDIFF_VECTOR_CLONES SegmentSums diff_segment(const Rgba8* __restrict a,
                                                const Rgba8* __restrict b, int n,
                                                std::uint8_t* __restrict error) {
  std::uint32_t sum = 0, sum_squares = 0;
  std::uint8_t max_r = 0, max_g = 0, max_b = 0, max_a = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t dr = std::max(a[i].r, b[i].r) - std::min(a[i].r, b[i].r);
    const std::uint8_t dg = std::max(a[i].g, b[i].g) - std::min(a[i].g, b[i].g);
    const std::uint8_t db = std::max(a[i].b, b[i].b) - std::min(a[i].b, b[i].b);
    const std::uint8_t da = std::max(a[i].a, b[i].a) - std::min(a[i].a, b[i].a);
    std::uint8_t m = std::max(std::max(dr, dg), db);
    sum += std::uint32_t(dr + dg + db);
    sum_squares += std::uint32_t(dr * dr + dg * dg + db * db);
    if constexpr (with_alpha) {
      m = std::max(m, da);
      sum += da;
      sum_squares += std::uint32_t(da * da);
    }
    error[i] = m;
    max_r = std::max(max_r, dr);
    max_g = std::max(max_g, dg);
    max_b = std::max(max_b, db);
    max_a = std::max(max_a, da);  // reported even when alpha is not compared
  }
  return {sum, sum_squares, {max_r, max_g, max_b, max_a}};
}

// Counts the non-zero error bytes into the histogram and returns how many there were (the
// differing pixels). Most pixels of a typical pair do not differ, so eight bytes are tested at a
// time and only the set bytes of a word are visited.
std::uint32_t add_differing_to_histogram(const std::uint8_t* error, int n, std::size_t* histogram) {
  std::uint32_t differing = 0;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, error + i, 8);
    while (word != 0) {
      const int shift = std::countr_zero(word) & ~7;
      ++histogram[(word >> shift) & 0xff];
      ++differing;
      word &= ~(std::uint64_t(0xff) << shift);
    }
  }
  for (; i < n; ++i)
    if (error[i] != 0) ++histogram[error[i]], ++differing;
  return differing;
}

// Each differing pixel's cause, from the ids alone (the error says whether it differs). The
// cause is computed as a number, not chosen by branches, so the loop vectorises.
static_assert(int(Cause::coverage) == 1 && int(Cause::visibility) == 2 && int(Cause::shading) == 3);
PIPEDIFF_VECTOR_CLONES void classify_segment(const std::uint32_t* __restrict id_a,
                                             const std::uint32_t* __restrict id_b,
                                             const std::uint8_t* __restrict error, int n,
                                             Cause* __restrict cause_map, CauseCounts& counts) {
  std::uint32_t coverage = 0, visibility = 0, shading = 0;
  for (int i = 0; i < n; ++i) {
    const int differs = error[i] != 0;
    const int same = id_a[i] == id_b[i];
    const int one_background = (id_a[i] == Frame::no_primitive) != (id_b[i] == Frame::no_primitive);
    // same id: shading (3); else one side background: coverage (1); else visibility (2)
    const int cause = differs * (same ? 3 : 2 - one_background);
    cause_map[i] = Cause(cause);
    coverage += cause == 1;
    visibility += cause == 2;
    shading += cause == 3;
  }
  counts.coverage += coverage;
  counts.visibility += visibility;
  counts.shading += shading;
}

bool within_tolerance(Rgba8 p, Rgba8 q, int tolerance, bool with_alpha) {
  return std::abs(p.r - q.r) <= tolerance && std::abs(p.g - q.g) <= tolerance &&
         std::abs(p.b - q.b) <= tolerance && (!with_alpha || std::abs(p.a - q.a) <= tolerance);
}

// Position-tolerant check of one side: does `other` hold a match for `p` within +-radius?
bool match_nearby(Rgba8 p, const Rgba8* other, int width, int height, int x, int y,
                  const ComparePolicy& policy) {
  const int y0 = std::max(0, y - policy.radius), y1 = std::min(height - 1, y + policy.radius);
  const int x0 = std::max(0, x - policy.radius), x1 = std::min(width - 1, x + policy.radius);
  for (int v = y0; v <= y1; ++v)
    for (int u = x0; u <= x1; ++u)
      if (within_tolerance(p, other[std::size_t(v) * width + u], policy.tolerance,
                           policy.include_alpha))
        return true;
  return false;
}

// One thread's share of the main pass.
struct BandResult {
  std::uint64_t sum = 0, sum_squares = 0;
  std::size_t failing_neighbourhood = 0;  // position_tolerant only
  int max_abs[4] = {0, 0, 0, 0};
  std::array<std::size_t, 256> histogram{};
  int worst_error = -1, worst_x = 0, worst_y = 0;
  CauseCounts causes;
};

void compare_rows(const Sides& s, const ComparePolicy& policy, int y_begin, int y_end,
                  std::uint8_t* error, Cause* cause_map, std::uint32_t* row_differing,
                  BandResult& out) {
  const bool position_tolerant = policy.kind == PolicyKind::position_tolerant;
  for (int y = y_begin; y < y_end; ++y) {
    std::uint32_t differing_in_row = 0;
    for (int x = 0; x < s.width; x += max_segment) {
      const int n = std::min(max_segment, s.width - x);
      const std::size_t at = std::size_t(y) * s.width + x;
      const SegmentSums sums = policy.include_alpha
                                   ? diff_segment<true>(s.a + at, s.b + at, n, error + at)
                                   : diff_segment<false>(s.a + at, s.b + at, n, error + at);
      out.sum += sums.sum;
      out.sum_squares += sums.sum_squares;
      for (int c = 0; c < 4; ++c) out.max_abs[c] = std::max<int>(out.max_abs[c], sums.max_abs[c]);
      int segment_max = std::max({sums.max_abs[0], sums.max_abs[1], sums.max_abs[2]});
      if (policy.include_alpha) segment_max = std::max<int>(segment_max, sums.max_abs[3]);

      const std::uint32_t differing =
          segment_max == 0 ? 0 : add_differing_to_histogram(error + at, n, out.histogram.data());
      out.histogram[0] += std::size_t(n) - differing;
      differing_in_row += differing;

      // The worst pixel: only a segment whose maximum beats the best so far is searched.
      if (segment_max > out.worst_error) {
        const auto* hit = static_cast<const std::uint8_t*>(std::memchr(error + at, segment_max, n));
        out.worst_error = segment_max;
        out.worst_x = x + int(hit - (error + at));
        out.worst_y = y;
      }

      if (position_tolerant && segment_max > policy.tolerance) {
        // Only pixels over tolerance where they stand need their neighbourhood searched.
        for (int i = 0; i < n; ++i) {
          if (error[at + i] <= policy.tolerance) continue;
          const bool pass_ab = match_nearby(s.a[at + i], s.b, s.width, s.height, x + i, y, policy);
          const bool pass_ba =
              pass_ab && match_nearby(s.b[at + i], s.a, s.width, s.height, x + i, y, policy);
          out.failing_neighbourhood += !pass_ba;
        }
      }

      if (s.id_a)
        classify_segment(s.id_a + at, s.id_b + at, error + at, n, cause_map + at, out.causes);
    }
    row_differing[y] = differing_in_row;
  }
}

// out[x] = in[x] + in[x + shift] for x < n. The buffers never overlap; saying so (restrict)
// lets the compiler vectorise without a run-time overlap check that can send it down the slow
// scalar path.
void add_shifted(const std::uint8_t* __restrict in, int shift, int n,
                 std::uint8_t* __restrict out) {
  for (int x = 0; x < n; ++x) out[x] = std::uint8_t(in[x] + in[x + shift]);
}

// column[x] += (added[x] != 0) - (removed[x] != 0): a band of rows moves down by one.
PIPEDIFF_VECTOR_CLONES void move_band(const std::uint8_t* __restrict added,
                                      const std::uint8_t* __restrict removed, int n,
                                      std::uint8_t* __restrict column) {
  for (int x = 0; x < n; ++x)
    column[x] = std::uint8_t(column[x] + (added[x] != 0) - (removed[x] != 0));
}

struct Window {
  int x = 0, y = 0;
  std::size_t count = 0;
};

// The largest sum of k adjacent entries of column (at most k x k = 256) and the first x where
// it starts, when it is more than to_beat (otherwise count 0: the search for x is skipped). For k =
// 16, runs of 2, 4 and 8 are built by doubling (each pass one vectorised byte add with no serial
// dependency; a run of 8 holds at most 128) and a window is two runs of 8. A smaller k only comes
// from an image under 16 pixels a side: summed directly.
PIPEDIFF_VECTOR_CLONES Window best_in_band(const std::vector<std::uint8_t>& column, int k,
                                           std::size_t to_beat, std::vector<std::uint8_t>& a,
                                           std::vector<std::uint8_t>& b) {
  const int width = int(column.size()), windows = width - k + 1;
  std::vector<int> small;
  if (k != 16) {
    small.assign(windows, 0);
    for (int x = 0; x < windows; ++x)
      for (int i = 0; i < k; ++i) small[x] += column[x + i];
  }
  auto window_at = [&](int x) { return k == 16 ? int(a[x]) + a[x + 8] : small[x]; };
  int most = 0;
  if (k == 16) {
    add_shifted(column.data(), 1, width - 1, a.data());
    add_shifted(a.data(), 2, width - 3, b.data());
    add_shifted(b.data(), 4, width - 7, a.data());
    // 16-bit lanes: eight windows per vector (a sum is at most 256).
    const std::uint8_t* run8 = a.data();
    std::int16_t most16 = 0;
    for (int x = 0; x < windows; ++x)
      most16 = std::max(most16, std::int16_t(run8[x] + run8[x + 8]));
    most = most16;
  } else {
    most = *std::max_element(small.begin(), small.end());
  }
  if (std::size_t(most) <= to_beat) return {};
  Window best{0, 0, std::size_t(most)};
  while (window_at(best.x) != most) ++best.x;
  return best;
}

// The densest k x k window whose top row lies in [y_begin, y_end). column[x] counts the
// differing pixels of column x within the current band of k rows. A band holding no more
// differing pixels than the best window so far cannot beat it, which skips most bands when
// differences are sparse.
Window densest_in_bands(const std::uint8_t* error, const std::uint32_t* row_differing, int width,
                        int k, int y_begin, int y_end) {
  std::vector<std::uint8_t> column(width, 0), scratch_a(width), scratch_b(width);
  auto row = [&](int y) { return error + std::size_t(y) * width; };
  std::size_t band = 0;
  for (int y = y_begin; y < y_begin + k; ++y) {
    for (int x = 0; x < width; ++x) column[x] += row(y)[x] != 0;
    band += row_differing[y];
  }
  Window best{0, y_begin, 0};
  for (int y = y_begin; y < y_end; ++y) {
    if (band > best.count) {
      const Window in_band = best_in_band(column, k, best.count, scratch_a, scratch_b);
      if (in_band.count > best.count) best = {in_band.x, y, in_band.count};
    }
    if (y + 1 < y_end) {
      if (row_differing[y] + row_differing[y + k] != 0)
        move_band(row(y + k), row(y), width, column.data());
      band += std::size_t(row_differing[y + k]) - row_differing[y];
    }
  }
  return best;
}

int thread_count(const Sides& s) {
  // Below a quarter megapixel, starting threads costs more than it saves.
  if (s.count() < (1u << 18)) return 1;
  const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::min({hardware, 8, s.height});
}

// Runs body(first_row, end_row, part) over `parts` contiguous bands of rows, in threads.
template <typename Body>
void for_bands(int rows, int parts, Body body) {
  if (parts <= 1) {
    body(0, rows, 0);
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(parts);
  for (int p = 0; p < parts; ++p) {
    const int begin = int(std::int64_t(rows) * p / parts);
    const int end = int(std::int64_t(rows) * (p + 1) / parts);
    threads.emplace_back(body, begin, end, p);
  }
  for (auto& t : threads) t.join();
}

bool decide_pass(const CompareResult& r, const ComparePolicy& policy) {
  switch (policy.kind) {
    case PolicyKind::exact: return r.pixels_differing == 0;
    case PolicyKind::threshold:
      return r.fraction_over_tolerance <= policy.max_fraction &&
             r.max_abs_overall < policy.hard_fail;
    case PolicyKind::position_tolerant:
      return r.pixels_over_tolerance == 0 && r.max_abs_overall < policy.hard_fail;
  }
  return false;
}

void check_policy(const ComparePolicy& policy) {
  if (policy.tolerance < 0)
    throw InputError("tolerance must be 0 or more, got " + std::to_string(policy.tolerance));
  if (!(policy.max_fraction >= 0.0))  // also refuses NaN
    throw InputError("max_fraction must be 0 or more, got " + std::to_string(policy.max_fraction));
  if (policy.radius < 0)
    throw InputError("radius must be 0 or more, got " + std::to_string(policy.radius));
}

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

CompareResult compare_sides(const Sides& s, const ComparePolicy& policy) {
  check_policy(policy);
  const std::size_t n = s.count();
  CompareResult r;
  r.width = s.width;
  r.height = s.height;
  r.densest.size = std::min({16, s.width, s.height});
  r.error.assign(n, 0);
  if (s.id_a) r.cause_map.assign(n, Cause::none);
  r.causes = s.id_a ? std::optional<CauseCounts>(CauseCounts{}) : std::nullopt;
  if (n == 0) {
    r.pass = decide_pass(r, policy);
    return r;
  }

  // Fast path: equal bytes need no arithmetic at all; the defaults above already describe them.
  r.identical = std::memcmp(s.a, s.b, n * sizeof(Rgba8)) == 0;
  if (r.identical) {
    r.histogram[0] = n;
    r.worst.a = r.worst.b = s.a[0];
    r.pass = decide_pass(r, policy);
    return r;
  }

  const int parts = thread_count(s);
  std::vector<BandResult> bands(parts);
  std::vector<std::uint32_t> row_differing(s.height);
  for_bands(s.height, parts, [&](int begin, int end, int p) {
    compare_rows(s, policy, begin, end, r.error.data(), r.cause_map.data(), row_differing.data(),
                 bands[p]);
  });

  std::uint64_t sum = 0, sum_squares = 0;
  int worst_error = -1;
  for (const BandResult& band : bands) {  // in row order, so the first worst pixel is kept
    sum += band.sum;
    sum_squares += band.sum_squares;
    r.pixels_over_tolerance += band.failing_neighbourhood;
    for (int c = 0; c < 4; ++c) r.max_abs[c] = std::max(r.max_abs[c], band.max_abs[c]);
    for (int e = 0; e < 256; ++e) r.histogram[e] += band.histogram[e];
    if (band.worst_error > worst_error) {
      worst_error = r.worst.error = band.worst_error;
      r.worst.x = band.worst_x;
      r.worst.y = band.worst_y;
    }
    if (r.causes) {
      r.causes->coverage += band.causes.coverage;
      r.causes->visibility += band.causes.visibility;
      r.causes->shading += band.causes.shading;
    }
  }
  r.pixels_differing = n - r.histogram[0];
  if (policy.kind != PolicyKind::position_tolerant)
    for (int e = policy.tolerance + 1; e < 256; ++e) r.pixels_over_tolerance += r.histogram[e];
  const std::size_t worst_at = std::size_t(r.worst.y) * s.width + r.worst.x;
  r.worst.a = s.a[worst_at];
  r.worst.b = s.b[worst_at];
  r.max_abs_overall = std::max({r.max_abs[0], r.max_abs[1], r.max_abs[2]});
  if (policy.include_alpha) r.max_abs_overall = std::max(r.max_abs_overall, r.max_abs[3]);

  const double samples = double(n) * (policy.include_alpha ? 4 : 3);
  r.sum_abs = sum;
  r.mean_abs = double(sum) / samples;
  r.rmse = std::sqrt(double(sum_squares) / samples);
  if (r.rmse > 0) r.psnr = 20.0 * std::log10(255.0 / r.rmse);
  r.fraction_over_tolerance = double(r.pixels_over_tolerance) / double(n);

  // The densest window: threads over the possible top rows, merged in row order.
  const int k = r.densest.size;
  const int tops = s.height - k + 1;
  const int window_parts = std::min(parts, tops);
  std::vector<Window> windows(window_parts);
  for_bands(tops, window_parts, [&](int begin, int end, int p) {
    windows[p] = densest_in_bands(r.error.data(), row_differing.data(), s.width, k, begin, end);
  });
  Window best = windows[0];
  for (const Window& w : windows)
    if (w.count > best.count) best = w;
  r.densest.x = best.x;
  r.densest.y = best.y;
  r.densest.count = best.count;

  r.pass = decide_pass(r, policy);
  return r;
}

void check_pixels(std::size_t have, int width, int height, const char* what) {
  if (width < 0 || height < 0 || have != std::size_t(width) * height)
    throw InputError(std::string(what) + " holds " + std::to_string(have) + " pixels, not " +
                     size_text(width, height));
}

void check_sizes(int wa, int ha, int wb, int hb) {
  if (wa != wb || ha != hb)
    throw InputError("image sizes differ: " + size_text(wa, ha) + " and " + size_text(wb, hb));
}

}  // namespace

CompareResult compare(const Image& a, const Image& b, const ComparePolicy& policy) {
  check_sizes(a.width, a.height, b.width, b.height);
  check_pixels(a.pixels.size(), a.width, a.height, "the first image");
  check_pixels(b.pixels.size(), b.width, b.height, "the second image");
  return compare_sides({a.pixels.data(), b.pixels.data(), nullptr, nullptr, a.width, a.height},
                       policy);
}

CompareResult compare(const Frame& a, const Frame& b, const ComparePolicy& policy) {
  check_sizes(a.width, a.height, b.width, b.height);
  check_pixels(a.colour.size(), a.width, a.height, "the first frame");
  check_pixels(b.colour.size(), b.width, b.height, "the second frame");
  const std::size_t n = std::size_t(a.width) * a.height;
  const bool ids = a.primitive.size() == n && b.primitive.size() == n;
  return compare_sides({a.colour.data(), b.colour.data(), ids ? a.primitive.data() : nullptr,
                        ids ? b.primitive.data() : nullptr, a.width, a.height},
                       policy);
}

}  // namespace pipediff
