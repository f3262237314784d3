#include "cfd/void_fraction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/errors.h"
#include "model/parallel_threshold.h"

namespace bedlab::cfd {

namespace {

// The 1-D shares of one axis: up to two cells with weights.
struct AxisShare {
  int n = 0;
  int cell[2]{};
  double w[2]{};
};

AxisShare axis_share(double x, double r, double h, int ncell, bool divided) {
  AxisShare s;
  int c = std::clamp(static_cast<int>(std::floor(x / h)), 0, ncell - 1);
  if (!divided) {
    s.n = 1;
    s.cell[0] = c;
    s.w[0] = 1.0;
    return s;
  }
  double lo = c * h, hi = (c + 1) * h;
  double below = (c > 0 && x - r < lo) ? sphere_fraction_below(lo - x, r) : 0.0;
  double above = (c < ncell - 1 && x + r > hi) ? 1.0 - sphere_fraction_below(hi - x, r) : 0.0;
  s.cell[s.n] = c;
  s.w[s.n++] = 1.0 - below - above;
  // Cells are at least one diameter wide, so a sphere reaches at most one neighbour per axis.
  if (below > 0) {
    s.cell[s.n] = c - 1;
    s.w[s.n++] = below;
  } else if (above > 0) {
    s.cell[s.n] = c + 1;
    s.w[s.n++] = above;
  }
  return s;
}
}  // namespace

Mapping mapping_from_name(const std::string& name) {
  if (name == "centre") return Mapping::centre;
  if (name == "divided") return Mapping::divided;
  throw InputError("gas.cfd.void_fraction_mapping", "= \"" + name + "\" is not allowed; use \"divided\" or \"centre\"");
}

double sphere_fraction_below(double s, double r) {
  // Spherical segment of height r + s: V = pi (r+s)^2 (3r - (r+s)) / 3; divided by 4/3 pi r^3.
  const double t = std::clamp(s / r, -1.0, 1.0);
  return 0.25 * (1 + t) * (1 + t) * (2 - t);
}

void map_particles(const Grid& g, Mapping mapping, const Particles& p, std::vector<CellShare>& shares) {
  const std::size_t np = p.n_local;
  shares.assign(np, CellShare{});
  const bool divided = mapping == Mapping::divided;
#pragma omp parallel for if (loops::parallel(long(np))) schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    const Vec3& x = p.pos[i];
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && x[a] >= 0 && x[a] <= g.length(a);
    if (!inside) continue;
    AxisShare s[3];
    for (int a = 0; a < 3; ++a) s[a] = axis_share(x[a], p.radius[i], g.h[a], g.n[a], divided);
    CellShare& out = shares[i];
    for (int k = 0; k < s[2].n; ++k)
      for (int j = 0; j < s[1].n; ++j)
        for (int ii = 0; ii < s[0].n; ++ii) {
          out.cell[out.n] = g.cell(s[0].cell[ii], s[1].cell[j], s[2].cell[k]);
          out.w[out.n++] = s[0].w[ii] * s[1].w[j] * s[2].w[k];
        }
  }
}

void solid_volume(const Grid& g, const Particles& p, const std::vector<CellShare>& shares, std::vector<double>& vs) {
  vs.assign(g.cells(), 0.0);
  for (std::size_t i = 0; i < shares.size(); ++i) {
    const double r = p.radius[i];
    const double vp = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const CellShare& s = shares[i];
    for (int k = 0; k < s.n; ++k) vs[s.cell[k]] += s.w[k] * vp;
  }
}

int void_fraction(const Grid& g, const std::vector<double>& vs, double eps_min, std::vector<double>& eps) {
  eps.resize(g.cells());
  const double V = g.volume();
  int clamped = 0;
  for (int c = 0; c < g.cells(); ++c) {
    double e = 1.0 - vs[c] / V;
    if (!(e >= eps_min)) {  // also catches NaN
      e = eps_min;
      ++clamped;
    }
    eps[c] = std::min(e, 1.0);
  }
  return clamped;
}

}  // namespace bedlab::cfd
