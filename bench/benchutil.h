#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

// Runs `work` `repeats` times and returns the median wall time in milliseconds (benchmarks
// report medians: single runs on a shared 2-core machine are noisy).
inline double medianMs(int repeats, const std::function<void(int)> &work)
{
    std::vector<double> times;
    times.reserve(size_t(repeats));
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        work(r);
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

inline void printResult(const char *name, double median, const char *unit, const char *limit)
{
    std::printf("%-40s median=%.3f %s  (target %s)\n", name, median, unit, limit);
    std::fflush(stdout);
}
