// summary.json of a run: resolved scene, effects built (and why), times, cost per effect, figures
// (the recorder's time averages, final values, the first void).
#pragma once
#include <string>

#include "engine/run_recorder.h"
#include "engine/simulation.h"

namespace bedlab::cli {

// The run's wall clock. A resumed run carries the earlier segments' wall time in its checkpoint
// (run_driver.cpp), so the summary's wall time and speeds cover the whole run; the cost per effect
// covers this process's segment.
struct RunClock {
  double segment_wall_s = 0;    // this process
  long long segment_steps = 0;  // steps this process took
  double earlier_wall_s = 0;    // the segments before, from the checkpoint
  int segments = 1;
};

Json run_summary(const Simulation& sim, const RunRecorder& rec, const RunClock& clock, const std::string& failure);

}  // namespace bedlab::cli
