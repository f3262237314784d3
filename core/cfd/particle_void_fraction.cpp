#include "cfd/particle_void_fraction.h"

#include <omp.h>

#include <numbers>
#include <algorithm>
#include <cmath>

#include "cfd/void_fraction.h"
#include "common/errors.h"
#include "model/parallel_threshold.h"

namespace bedlab::cfd {

namespace {
constexpr double kPi = std::numbers::pi;

// Shares of a sphere (centre x, radius r) over the bins of edge h along one axis; volume beyond
// the first and last bin stays in them (as in void_fraction.cpp).
struct AxisBins {
  int first = 0, n = 0;
  std::array<double, 8> w{};
};
int first_bin(double x, double r, double h, int nbin) {
  return std::clamp(static_cast<int>(std::floor((x - r) / h)), 0, nbin - 1);
}
int last_bin(double x, double r, double h, int nbin, int lo) {
  return std::clamp(static_cast<int>(std::floor((x + r) / h)), lo, std::min(nbin - 1, lo + 7));
}
// Whether the sphere's bins along the axis meet [b0, b1).
bool reaches(double x, double r, double h, int nbin, int b0, int b1) {
  const int lo = first_bin(x, r, h, nbin);
  return lo < b1 && last_bin(x, r, h, nbin, lo) >= b0;
}
AxisBins axis_bins(double x, double r, double h, int nbin) {
  AxisBins s;
  const int lo = first_bin(x, r, h, nbin);
  const int hi = last_bin(x, r, h, nbin, lo);
  s.first = lo;
  s.n = hi - lo + 1;
  double below = 0;  // share below the lower edge of the current bin
  for (int b = lo; b <= hi; ++b) {
    const double upper = (b == hi) ? 1.0 : sphere_fraction_below((b + 1) * h - x, r);
    s.w[b - lo] = upper - below;
    below = upper;
  }
  return s;
}
}  // namespace

ParticleVoidFraction particle_void_fraction_from_name(const std::string& name) {
  if (name == "centred_box") return ParticleVoidFraction::centred_box;
  if (name == "cell_shares") return ParticleVoidFraction::cell_shares;
  if (name == "paired_box") return ParticleVoidFraction::paired_box;
  throw InputError("gas.cfd.particle_void_fraction",
                   "= \"" + name + "\" is not allowed; use \"centred_box\", \"cell_shares\" or \"paired_box\"");
}

void BoxVoidFraction::setup(const Grid& g, double bin_m) {
  g_ = g;
  for (int a = 0; a < 3; ++a) {
    nb_[a] = std::max(1, static_cast<int>(std::lround(g.length(a) / bin_m)));
    hb_[a] = g.length(a) / nb_[a];
  }
  bins_.assign(static_cast<std::size_t>(nb_[0]) * nb_[1] * nb_[2], 0.0);
  table_.assign(static_cast<std::size_t>(nb_[0] + 1) * (nb_[1] + 1) * (nb_[2] + 1), 0.0);
}

BoxVoidFraction::At BoxVoidFraction::at(int a, double x) const {
  const double s = std::clamp(x / hb_[a], 0.0, static_cast<double>(nb_[a]));
  const int i = std::min(static_cast<int>(s), nb_[a] - 1);
  return {i, s - i};
}

double BoxVoidFraction::prefix(const At& x, const At& y, const At& z) const {
  const int sx = 1, sy = nb_[0] + 1, sz = (nb_[0] + 1) * (nb_[1] + 1);
  const double* T = table_.data() + x.i * sx + y.i * sy + z.i * sz;
  // The prefix integral of a piecewise-constant density is trilinear inside each bin.
  const double x00 = T[0] + x.t * (T[sx] - T[0]), x10 = T[sy] + x.t * (T[sy + sx] - T[sy]);
  const double x01 = T[sz] + x.t * (T[sz + sx] - T[sz]), x11 = T[sz + sy] + x.t * (T[sz + sy + sx] - T[sz + sy]);
  const double y0 = x00 + y.t * (x10 - x00), y1 = x01 + y.t * (x11 - x01);
  return y0 + z.t * (y1 - y0);
}

void BoxVoidFraction::compute(const Particles& p, double eps_min, std::vector<double>& eps, bool exclude_self) {
  const std::size_t np = p.n_local;
  const int nx = nb_[0], nxy = nb_[0] * nb_[1];
  auto inside = [&](const Vec3& x) {
    for (int a = 0; a < 3; ++a)
      if (!(x[a] >= 0 && x[a] <= g_.length(a))) return false;
    return true;
  };
  // Only the bin rows (along y) that a particle or its box reaches are filled and summed: the
  // freeboard above them is never read (each box's top lies below y_max + half a cell).
  double y_top = 0;
  for (std::size_t i = 0; i < np; ++i)
    if (inside(p.pos[i])) y_top = std::max(y_top, p.pos[i].y + p.radius[i]);
  const double e_y = std::min(g_.h[1], g_.length(1));
  const int rows = std::min(nb_[1], static_cast<int>((std::max(y_top, 0.5 * e_y) + 0.5 * e_y) / hb_[1]) + 2);
  for (int k = 0; k < nb_[2]; ++k) std::fill_n(bins_.begin() + static_cast<std::ptrdiff_t>(k) * nxy, rows * nx, 0.0);
  // Deposit: each thread adds into its own range of x bins, every particle in index order, so
  // each bin receives its particles' shares in the same order on any number of threads.
#pragma omp parallel if (loops::parallel(long(np)))
  {
    const int th = omp_get_thread_num(), nth = omp_get_num_threads();
    const int x0 = nx * th / nth, x1 = nx * (th + 1) / nth;
    for (std::size_t i = 0; i < np; ++i) {
      const Vec3& x = p.pos[i];
      const double r = p.radius[i];
      if (!inside(x) || !reaches(x.x, r, hb_[0], nx, x0, x1)) continue;
      const double vp = 4.0 / 3.0 * kPi * r * r * r;
      const AxisBins bx = axis_bins(x.x, r, hb_[0], nb_[0]), by = axis_bins(x.y, r, hb_[1], nb_[1]),
                     bz = axis_bins(x.z, r, hb_[2], nb_[2]);
      const int ia = std::max(0, x0 - bx.first), ib = std::min(bx.n, x1 - bx.first);
      for (int k = 0; k < bz.n; ++k)
        for (int j = 0; j < by.n; ++j) {
          const double wjk = vp * by.w[j] * bz.w[k];
          double* row = bins_.data() + (bz.first + k) * nxy + (by.first + j) * nx + bx.first;
          for (int ii = ia; ii < ib; ++ii) row[ii] += wjk * bx.w[ii];
        }
    }
  }
  // table(i, j, k) = solid volume of bins [0, i) x [0, j) x [0, k).
  const int sy = nb_[0] + 1, sz = (nb_[0] + 1) * (nb_[1] + 1);
  for (int k = 0; k < nb_[2]; ++k)
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < nb_[0]; ++i) {
        double* T = table_.data() + (i + 1) + (j + 1) * sy + (k + 1) * sz;
        *T = bins_[k * nxy + j * nx + i] + T[-1] + T[-sy] + T[-sz] - T[-1 - sy] - T[-1 - sz] - T[-sy - sz] + T[-1 - sy - sz];
      }
  eps.assign(np, 1.0);
#pragma omp parallel for if (loops::parallel(long(np))) schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    const Vec3& x = p.pos[i];
    if (!inside(x)) continue;
    At lo[3], hi[3];  // the box's faces in the table, each found once for its eight corners
    double vol = 1;
    for (int a = 0; a < 3; ++a) {
      const double L = g_.length(a), e = std::min(g_.h[a], L);
      const double l = std::clamp(x[a] - 0.5 * e, 0.0, L - e);
      lo[a] = at(a, l);
      hi[a] = at(a, l + e);
      vol *= e;
    }
    const double vs = prefix(hi[0], hi[1], hi[2]) - prefix(lo[0], hi[1], hi[2]) - prefix(hi[0], lo[1], hi[2]) -
                      prefix(hi[0], hi[1], lo[2]) + prefix(lo[0], lo[1], hi[2]) + prefix(lo[0], hi[1], lo[2]) +
                      prefix(hi[0], lo[1], lo[2]) - prefix(lo[0], lo[1], lo[2]);
    // paired_box: the box always holds the particle itself, so its own volume is left out (solid
    // fraction of the rest of the box); with it a uniform packing reads denser around every particle.
    const double vp = exclude_self ? 4.0 / 3.0 * kPi * p.radius[i] * p.radius[i] * p.radius[i] : 0.0;
    const double e = 1.0 - std::max(0.0, vs - vp) / (vol - vp);
    eps[i] = (e >= eps_min) ? std::min(e, 1.0) : eps_min;
  }
}

}  // namespace bedlab::cfd
