#include "stop_signal.h"

#include <pthread.h>

#include "parallel/comm.h"

namespace bedlab::cli {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void record_signal(int s) { g_signal = s; }
}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  sigset_t mask;
  sigemptyset(&mask);
  for (std::size_t k = 0; k < kSignals.size(); ++k) {
    old_[k] = std::signal(kSignals[k], record_signal);
    sigaddset(&mask, kSignals[k]);
  }
  // A parent may hand the signals down blocked (some CI harnesses and batch wrappers do); the ranks
  // mpiexec starts inherit that. Unblock them here: a process-directed signal then reaches this
  // thread whatever the worker threads block.
  pthread_sigmask(SIG_UNBLOCK, &mask, &old_mask_);
}

StopSignals::~StopSignals() {
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  for (std::size_t k = 0; k < kSignals.size(); ++k) std::signal(kSignals[k], old_[k] == SIG_ERR ? SIG_DFL : old_[k]);
}

int StopSignals::stop_requested(long long step, int every) const {
  if (parallel::size() <= 1) return g_signal;
  if (step % every != 0) return 0;
  return static_cast<int>(parallel::allreduce_max(static_cast<double>(g_signal)));
}

}  // namespace bedlab::cli
