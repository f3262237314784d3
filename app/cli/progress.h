// The terminal progress line of long runs: simulated time, wall time, ETA, speed.
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace bedlab::cli {

class Progress {
 public:
  Progress(double t_end_s, double every_wall_s, bool quiet);
  // Prints when `every_wall_s` has passed since the last line (always on final = true).
  void update(double t_s, bool final = false);
  double wall_s() const;

 private:
  double t_end_, every_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace bedlab::cli
