// SIGINT, SIGTERM and SIGUSR1 during `run` / `resume`: the handler only records the signal; the
// run loop asks stop_requested() after each step and then ends with a checkpoint at the current
// time (run_driver.cpp), so a long run stopped by hand or by a batch system loses no work.
// SIGUSR1 is the one to send to Open MPI's mpiexec: it forwards SIGUSR1 to every rank at once,
// while on SIGTERM / SIGINT it waits 1 s, sends SIGTERM and kills the ranks 1 s later.
#pragma once

#include <array>
#include <csignal>

namespace bedlab::cli {

// Installs the handlers for the lifetime of the object (restoring the previous ones after).
class StopSignals {
 public:
  static constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGUSR1};

  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  // The signal asked for (one of kSignals), or 0. Under mpirun every rank must call it at the
  // same step: it then agrees across the ranks (a collective every `every` steps, at `step`).
  int stop_requested(long long step, int every = 64) const;

 private:
  std::array<void (*)(int), kSignals.size()> old_{};
  sigset_t old_mask_{};
};

}  // namespace bedlab::cli
