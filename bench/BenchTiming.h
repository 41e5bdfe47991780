// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file BenchTiming.h
 * @brief Wall-clock timing for the benchmarks: the median of repeated runs.
 */
#ifndef ags_BenchTiming_h
#define ags_BenchTiming_h

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace ags
{
namespace bench
{

inline double MedianSeconds(int repetitions, const std::function<void()>& work)
{
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

} // namespace bench
} // namespace ags

#endif
