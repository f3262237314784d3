// summary.json of a run: resolved scene, effects built (and why), times, cost per effect, figures
// (the recorder's time averages, final values, the first void).
#pragma once
#include <string>

#include "engine/run_recorder.h"
#include "engine/simulation.h"

namespace bedlab::cli {

Json run_summary(const Simulation& sim, const RunRecorder& rec, double wall_s, const std::string& failure);

}  // namespace bedlab::cli
