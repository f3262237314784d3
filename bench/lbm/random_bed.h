// A loose random packing of equal spheres for tests and benchmarks (no dependency on the DEM):
// spheres start on a jittered loose lattice above the floor, then a few hundred position-based
// iterations let them fall (a fixed downward shift) and push overlapping pairs and walls apart,
// which settles them into a random packing of solid fraction ~0.55-0.6. SI units.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/vec3.h"

namespace bedlab::lbm::testing {

// Box [0, box.x] x [0, box.y] x [0, box.z], gravity along -y. Returns sphere centres.
inline std::vector<Vec3> random_bed(int count, double d, const Vec3& box, unsigned seed, int iterations = 400) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jit(-0.1 * d, 0.1 * d);
  const double sp = 1.05 * d;
  const int nx = std::max(1, int(box.x / sp)), nz = std::max(1, int(box.z / sp));
  std::vector<Vec3> p(count);
  for (int k = 0; k < count; ++k) {
    int ix = k % nx, iz = (k / nx) % nz, iy = k / (nx * nz);
    p[k] = {0.5 * d + ix * (box.x - d) / std::max(1, nx - 1) + jit(rng), 0.5 * d + iy * sp + jit(rng),
            0.5 * d + iz * (box.z - d) / std::max(1, nz - 1) + jit(rng)};
  }
  // Cell list with cells of size d.
  const int cx = std::max(1, int(box.x / d)), cz = std::max(1, int(box.z / d));
  for (int it = 0; it < iterations; ++it) {
    double ymax = 0;
    for (auto& q : p) ymax = std::max(ymax, q.y);
    const int cy = int(ymax / d) + 2;
    std::vector<std::vector<int>> cells(std::size_t(cx) * cy * cz);
    auto cid = [&](const Vec3& q, int& a, int& b, int& c) {
      a = std::clamp(int(q.x / d), 0, cx - 1);
      b = std::clamp(int(q.y / d), 0, cy - 1);
      c = std::clamp(int(q.z / d), 0, cz - 1);
    };
    for (int k = 0; k < count; ++k) {
      int a, b, c;
      cid(p[k], a, b, c);
      cells[(std::size_t(c) * cy + b) * cx + a].push_back(k);
    }
    const double fall = it < iterations - 50 ? 0.02 * d : 0.0;
    std::vector<Vec3> dp(count, Vec3{0, -fall, 0});
    for (int k = 0; k < count; ++k) {
      int a, b, c;
      cid(p[k], a, b, c);
      for (int zc = std::max(0, c - 1); zc <= std::min(cz - 1, c + 1); ++zc)
        for (int yc = std::max(0, b - 1); yc <= std::min(cy - 1, b + 1); ++yc)
          for (int xc = std::max(0, a - 1); xc <= std::min(cx - 1, a + 1); ++xc)
            for (int m : cells[(std::size_t(zc) * cy + yc) * cx + xc]) {
              if (m == k) continue;
              Vec3 r = p[k] - p[m];
              double dist = norm(r);
              if (dist < d && dist > 1e-12) dp[k] += r * (0.5 * (d - dist) / dist);
            }
    }
    for (int k = 0; k < count; ++k) {
      Vec3& q = p[k];
      q += dp[k];
      q.x = std::clamp(q.x, 0.5 * d, box.x - 0.5 * d);
      q.y = std::max(q.y, 0.5 * d);
      q.z = std::clamp(q.z, 0.5 * d, box.z - 0.5 * d);
    }
  }
  return p;
}

}  // namespace bedlab::lbm::testing
