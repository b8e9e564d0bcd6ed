// fn(i) for every i in [0, count), the indices taken in turn by `threads` threads (the calling
// thread one of them), for work whose items write apart from each other. fn must not throw.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace pipediff {

template <class F>
void parallel_for(int count, int threads, F&& fn) {
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i; (i = next++) < count;) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

}  // namespace pipediff
