#include "metrics/bed_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace bedlab {

BedMetrics bed_metrics(const Particles& p, const Vec3& box) {
  BedMetrics m;
  const std::size_t n = p.n_local;
  if (n == 0) return m;
  double dsum = 0;
  m.top_centre_m = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = 2 * p.radius[i];
    dsum += d;
    m.particle_volume_m3 += std::numbers::pi * d * d * d / 6.0;
    m.top_centre_m = std::max(m.top_centre_m, p.pos[i].y);
  }
  const double col = 2 * dsum / n;
  const int nx = std::max(1, static_cast<int>(std::lround(box.x / col)));
  const int nz = std::max(1, static_cast<int>(std::lround(box.z / col)));
  std::vector<double> top(static_cast<std::size_t>(nx) * nz, -1e300);
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = std::clamp(static_cast<int>(p.pos[i].x / box.x * nx), 0, nx - 1);
    const int iz = std::clamp(static_cast<int>(p.pos[i].z / box.z * nz), 0, nz - 1);
    double& t = top[static_cast<std::size_t>(iz) * nx + ix];
    t = std::max(t, p.pos[i].y + p.radius[i]);
  }
  double sum = 0;
  int used = 0;
  for (double t : top)
    if (t > -1e299) { sum += t; ++used; }
  m.bed_height_m = sum / used;
  m.bed_void_fraction = 1.0 - m.particle_volume_m3 / (box.x * box.z * m.bed_height_m);
  return m;
}

}  // namespace bedlab
