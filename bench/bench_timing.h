#pragma once
// Timing for the benchmarks: the median wall time of several runs, which a
// stray slow run (page faults, another process) does not move.

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace wm::bench {

inline double medianSeconds(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < std::max(1, runs); ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace wm::bench
