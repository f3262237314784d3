#include "progress.h"

#include <unistd.h>

#include <algorithm>

namespace bedlab::cli {

Progress::Progress(double t_start_s, double t_end_s, double every_wall_s, bool quiet)
    : t_start_(t_start_s), t_end_(t_end_s), every_(every_wall_s), quiet_(quiet), tty_(isatty(fileno(stderr))) {
  start_ = last_ = std::chrono::steady_clock::now();
}

ProgressEstimate progress_estimate(double t_start_s, double t_s, double t_end_s, double wall_s) {
  ProgressEstimate e;
  e.fraction = t_end_s > 0 ? t_s / t_end_s : 1;
  e.speed = wall_s > 0 ? (t_s - t_start_s) / wall_s : 0;
  e.eta_s = e.speed > 0 ? (t_end_s - t_s) / e.speed : 0;
  return e;
}

double Progress::wall_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double t_s, bool final) {
  if (quiet_) return;
  auto now = std::chrono::steady_clock::now();
  if (!final && std::chrono::duration<double>(now - last_).count() < every_) return;
  last_ = now;
  const double wall = wall_s();
  const ProgressEstimate e = progress_estimate(t_start_, t_s, t_end_, wall);
  std::fprintf(stderr, "%st = %.4f / %.4f s  (%5.1f %%)  wall %.1f s  ETA %.1f s  %.3g sim s per wall s%s",
               tty_ ? "\r" : "", t_s, t_end_, 100 * e.fraction, wall, std::max(0.0, e.eta_s), e.speed,
               (tty_ && !final) ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace bedlab::cli
