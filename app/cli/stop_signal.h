// SIGINT and SIGTERM during `run` / `resume`: the handler only records the signal; the run loop
// asks stop_requested() after each step and then ends with a checkpoint at the current time
// (run_driver.cpp), so a long run stopped by hand or by a batch system loses no work.
#pragma once

namespace bedlab::cli {

// Installs the handlers for the lifetime of the object (restoring the previous ones after).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  // The signal asked for (SIGINT or SIGTERM), or 0. Under mpirun every rank must call it at the
  // same step: it then agrees across the ranks (a collective every `every` steps, at `step`).
  int stop_requested(long long step, int every = 64) const;

 private:
  void (*old_int_)(int) = nullptr;
  void (*old_term_)(int) = nullptr;
};

}  // namespace bedlab::cli
