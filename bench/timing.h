#pragma once
// Wall-clock timing: medians over repetitions, run side by side so that
// machine noise falls on every variant alike.

#include <chrono>
#include <functional>
#include <vector>

namespace paprsek::bench {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start);
double median(std::vector<double> values);

/// Runs every function once to warm up, then `reps` rounds of all of them
/// in turn. Returns the milliseconds of each timed run, per function.
std::vector<std::vector<double>> timeInterleaved(int reps,
                                                 const std::vector<std::function<void()>>& fns);

}  // namespace paprsek::bench
