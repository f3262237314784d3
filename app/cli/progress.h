// The terminal progress line of long runs: simulated time, wall time, ETA, speed.
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace bedlab::cli {

struct ProgressEstimate {
  double fraction;        // t / t_end
  double speed;           // simulated s per wall s of this process
  double eta_s;           // wall s left at that speed
};

// `t_start_s` is where this process started stepping (the checkpoint time of a resumed run):
// the speed and the ETA count only the simulated time this process has advanced.
ProgressEstimate progress_estimate(double t_start_s, double t_s, double t_end_s, double wall_s);

class Progress {
 public:
  Progress(double t_start_s, double t_end_s, double every_wall_s, bool quiet);
  // Prints when `every_wall_s` has passed since the last line (always on final = true).
  void update(double t_s, bool final = false);
  double wall_s() const;

 private:
  double t_start_, t_end_, every_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace bedlab::cli
