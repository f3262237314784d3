#include "stop_signal.h"

#include <csignal>

#include "parallel/comm.h"

namespace bedlab::cli {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void record_signal(int s) { g_signal = s; }
}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  old_int_ = std::signal(SIGINT, record_signal);
  old_term_ = std::signal(SIGTERM, record_signal);
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, old_int_ == SIG_ERR ? SIG_DFL : old_int_);
  std::signal(SIGTERM, old_term_ == SIG_ERR ? SIG_DFL : old_term_);
}

int StopSignals::stop_requested(long long step, int every) const {
  if (parallel::size() <= 1) return g_signal;
  if (step % every != 0) return 0;
  return static_cast<int>(parallel::allreduce_max(static_cast<double>(g_signal)));
}

}  // namespace bedlab::cli
