#pragma once
// Wall-clock time of a stage (monotonic), in milliseconds: the one timer of fps.csv, run.json,
// bench.json and the progress line.
#include <chrono>

namespace skyrender {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;
  Stopwatch() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  double elapsed_ms() const { return ms_between(start_, Clock::now()); }
  double elapsed_s() const { return elapsed_ms() / 1000.0; }
  Clock::time_point start() const { return start_; }

  static double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  }

 private:
  Clock::time_point start_;
};

}  // namespace skyrender
