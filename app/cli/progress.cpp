#include "progress.h"

#include <unistd.h>

namespace bedlab::cli {

Progress::Progress(double t_end_s, double every_wall_s, bool quiet)
    : t_end_(t_end_s), every_(every_wall_s), quiet_(quiet), tty_(isatty(fileno(stderr))) {
  start_ = last_ = std::chrono::steady_clock::now();
}

double Progress::wall_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double t_s, bool final) {
  if (quiet_) return;
  auto now = std::chrono::steady_clock::now();
  if (!final && std::chrono::duration<double>(now - last_).count() < every_) return;
  last_ = now;
  double wall = wall_s();
  double frac = t_end_ > 0 ? t_s / t_end_ : 1;
  double eta = frac > 0 ? wall * (1 - frac) / frac : 0;
  double speed = wall > 0 ? t_s / wall : 0;
  std::fprintf(stderr, "%st = %.4f / %.4f s  (%5.1f %%)  wall %.1f s  ETA %.1f s  %.3g sim s per wall s%s",
               tty_ ? "\r" : "", t_s, t_end_, 100 * frac, wall, final ? 0.0 : eta, speed,
               (tty_ && !final) ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace bedlab::cli
