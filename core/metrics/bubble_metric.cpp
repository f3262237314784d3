#include "metrics/bubble_metric.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace bedlab {

namespace {
constexpr int kSub = 8;  // sub-columns per particle diameter and axis
}  // namespace

BubbleMetric bubble_metric(const Particles& p, const Vec3& box, double d, double bed_height_m,
                           const BubbleMetricSettings& s) {
  BubbleMetric out;
  if (!(d > 0) || p.n_local == 0) return out;
  const int nx = std::max(2, static_cast<int>(std::lround(box.x / (0.5 * d))));
  const int ny = std::max(2, static_cast<int>(std::lround(box.y / (0.5 * d))));
  const double cx = box.x / nx, cy = box.y / ny;
  std::vector<double> solid(static_cast<std::size_t>(nx) * ny, 0.0);
  std::vector<std::pair<int, double>> parts;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double r = p.radius[i], h = 2 * r / kSub;
    parts.clear();
    double sum = 0;
    // Sphere volume per sub-column: chord 2 sqrt(r^2 - a^2 - b^2) times the sub-column area.
    for (int a = 0; a < kSub; ++a)
      for (int b = 0; b < kSub; ++b) {
        const double dx = -r + (a + 0.5) * h, dy = -r + (b + 0.5) * h;
        const double q = r * r - dx * dx - dy * dy;
        if (q <= 0) continue;
        const double v = 2 * std::sqrt(q) * h * h;
        const int ix = std::clamp(static_cast<int>(std::floor((p.pos[i].x + dx) / cx)), 0, nx - 1);
        const int iy = std::clamp(static_cast<int>(std::floor((p.pos[i].y + dy) / cy)), 0, ny - 1);
        parts.emplace_back(iy * nx + ix, v);
        sum += v;
      }
    const double scale = 4.0 / 3.0 * std::numbers::pi * r * r * r / sum;
    for (const auto& [c, v] : parts) solid[c] += v * scale;
  }
  const double window_volume = 4 * cx * cy * box.z;
  auto eps_w = [&](int wx, int wy) {
    const double v = solid[wy * nx + wx] + solid[wy * nx + wx + 1] + solid[(wy + 1) * nx + wx] +
                     solid[(wy + 1) * nx + wx + 1];
    return 1 - v / window_volume;
  };
  std::vector<char> covered(solid.size(), 0);
  for (int wx = 0; wx + 1 < nx; ++wx) {
    int roof = -1;  // highest dense window in this x range
    for (int wy = ny - 2; wy >= 0 && roof < 0; --wy)
      if (eps_w(wx, wy) < s.roof_threshold) roof = wy;
    for (int wy = 0; wy < roof; ++wy) {
      if (eps_w(wx, wy) <= s.void_threshold) continue;
      ++out.void_windows;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) covered[(wy + b) * nx + wx + a] = 1;
    }
  }
  out.present = out.void_windows > 0;
  const double area = std::count(covered.begin(), covered.end(), 1) * cx * cy;
  out.area_fraction = bed_height_m > 0 ? area / (box.x * bed_height_m) : 0.0;
  return out;
}

}  // namespace bedlab
