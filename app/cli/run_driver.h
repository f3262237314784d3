// The loop shared by `run` and `resume`: step the simulation to the scene's end, sampling the
// time series, writing snapshots, PNGs and atomic checkpoints on their schedules, then the
// summary. A numerical failure stops the loop and everything computed so far is kept; so does
// SIGINT, SIGTERM or SIGUSR1, which also writes a checkpoint at the current step.
#pragma once
#include <filesystem>

#include "engine/run_recorder.h"
#include "engine/simulation.h"
#include "png_output.h"

namespace bedlab::cli {

struct DriveOptions {
  std::filesystem::path out;
  double png_every_s = 0;
  PngOptions png;
  bool quiet = false;
  bool resumed = false;  // continue the files in `out` from the simulation's current time
  double earlier_wall_s = 0;  // a resumed run: the wall time of its earlier segments
  int earlier_segments = 0;
};

// The checkpoint's record of the run's wall clock: {wall s so far, segments so far}.
inline constexpr const char* kRunClockKey = "cli/run_clock";

// Returns the exit status: kExitOk, kExitNumerical, or 128 + the signal when a stop signal
// stopped the run (after writing a checkpoint at the step it stopped at; stop_signal.h).
int drive(Simulation& sim, const DriveOptions& o);

// Where run and resume keep the checkpoint.
inline std::filesystem::path checkpoint_path(const std::filesystem::path& out) { return out / "checkpoint.h5"; }

}  // namespace bedlab::cli
