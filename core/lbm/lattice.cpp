// Lattice: construction, boundary resolution, Zou-He, fused stream-collide sweep, probes.
#include "lbm/lattice.h"
#include "lbm/lattice_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

namespace bedlab::lbm {

template <class T>
void Lattice<T>::FreeDeleter::operator()(T* p) const { std::free(p); }

template <class T>
Lattice<T>::Lattice(const LatticeSpec& s) : spec_(s) {
  if (s.nx < 3 || s.ny < 3 || s.nz < 3) throw std::invalid_argument("lattice needs at least 3 nodes per axis");
  for (int a = 0; a < 3; ++a) {
    bool pmin = s.bc[2 * a] == Bc::Periodic, pmax = s.bc[2 * a + 1] == Bc::Periodic;
    if (pmin != pmax) throw std::invalid_argument("a periodic face needs a periodic opposite face");
  }
  for (int f = 0; f < 6; ++f) {
    if (s.bc[f] == Bc::VelocityInlet && f != 2) throw std::invalid_argument("velocity inlet only on y_min");
    if (s.bc[f] == Bc::PressureOutlet && f != 3) throw std::invalid_argument("pressure outlet only on y_max");
  }
  if (!(s.tau > 0.5)) throw std::invalid_argument("tau must exceed 1/2, got " + std::to_string(s.tau));
  rates_.omega_plus = 1.0 / s.tau;
  rates_.omega_minus = s.collision == Collision::TRT ? 1.0 / (0.5 + s.trt_magic / (s.tau - 0.5)) : rates_.omega_plus;
  ncell_ = std::size_t(s.nx) * s.ny * s.nz;
  constexpr std::size_t line = 64 / sizeof(T);
  stride_ = (ncell_ + line - 1) / line * line;
  // Zeroed pads before, between and after the copies: the vector sweep computes whole 64-byte lines
  // with the interior offsets (edge lanes are recomputed, lanes outside the row are discarded), so
  // its loads may reach one plane + one row + one line beyond either end of a copy.
  pad_ = (std::size_t(s.nx) * s.ny + s.nx + 1 + 2 * line + line - 1) / line * line;
  const std::size_t total = 2 * std::size_t(Q) * stride_ + 3 * pad_;
  mem_.reset(static_cast<T*>(std::aligned_alloc(64, total * sizeof(T))));
  if (!mem_) throw std::bad_alloc();
  T* m = mem_.get();
#pragma omp parallel for schedule(static) if (ncell_ >= kParallelCells)
  for (std::size_t c = 0; c < total; ++c) m[c] = T(0);
  cur_ = m + pad_;
  nxt_ = m + 2 * pad_ + std::size_t(Q) * stride_;
  // Pull tables of the 27 node classes, from resolve() at one representative node of each.
  for (int cz = 0; cz < 3; ++cz)
    for (int cy = 0; cy < 3; ++cy)
      for (int cx = 0; cx < 3; ++cx) {
        const int x = cx == 0 ? 0 : (cx == 1 ? 1 : s.nx - 1), y = cy == 0 ? 0 : (cy == 1 ? 1 : s.ny - 1),
                  z = cz == 0 ? 0 : (cz == 1 ? 1 : s.nz - 1);
        PullClass& pc = cls_[cx + 3 * cy + 9 * cz];
        pc.open = 0;
        for (int i = 0; i < Q; ++i) {
          std::size_t sc;
          bool op;
          const int j = resolve(x, y, z, i, sc, op);
          pc.off[i] = std::ptrdiff_t(std::size_t(j) * stride_) + (std::ptrdiff_t(sc) - std::ptrdiff_t(cell(x, y, z)));
          if (op) pc.open |= 1u << i;
          pc.dy[i] = std::int8_t(int(sc / std::size_t(s.nx) % std::size_t(s.ny)) - y);
        }
      }
}

template <class T>
void Lattice<T>::fill_equilibrium(double drho, const Vec3& u) {
  for (int i = 0; i < Q; ++i) {
    T v = equilibrium<T>(i, T(drho), T(u.x), T(u.y), T(u.z));
    T* p = cur_ + std::size_t(i) * stride_;
    T* q = nxt_ + std::size_t(i) * stride_;
#pragma omp parallel for schedule(static) if (ncell_ >= kParallelCells)
    for (std::size_t c = 0; c < ncell_; ++c) p[c] = q[c] = v;
  }
}

template <class T>
int Lattice<T>::resolve(int x, int y, int z, int i, std::size_t& src_cell, bool& open) const {
  const int n[3] = {spec_.nx, spec_.ny, spec_.nz};
  const int p[3] = {x, y, z};
  int d[3] = {EX[i], EY[i], EZ[i]};
  int s[3] = {x - d[0], y - d[1], z - d[2]};
  bool noslip = false;
  open = false;
  for (int a = 0; a < 3; ++a) {
    if (s[a] >= 0 && s[a] < n[a]) continue;
    switch (spec_.bc[2 * a + (s[a] >= n[a] ? 1 : 0)]) {
      case Bc::Periodic: s[a] = s[a] < 0 ? s[a] + n[a] : s[a] - n[a]; break;
      case Bc::NoSlip: noslip = true; break;
      case Bc::FreeSlip: s[a] = p[a]; d[a] = -d[a]; break;
      default: open = true; break;
    }
  }
  if (noslip || open) {
    if (noslip) open = false;
    src_cell = cell(x, y, z);
    return opp(i);
  }
  src_cell = cell(s[0], s[1], s[2]);
  return direction_index(d[0], d[1], d[2]);
}

template <class T>
void Lattice<T>::zou_he(T* g, unsigned unknown, bool at_min) const {
  double u[3] = {0, 0, 0};
  if (at_min) {
    u[0] = u_in_.x; u[1] = u_in_.y; u[2] = u_in_.z;
  } else {
    double s0 = 0, sk = 0;  // rho0 u_y = sum_{e_y=0} g + 2 sum_{e_y=+1} g - drho_out (Zou & He 1997)
    for (int i = 0; i < Q; ++i) {
      if (EY[i] == 0) s0 += g[i];
      else if (EY[i] == 1) sk += g[i];
    }
    u[1] = s0 + 2 * sk - drho_out_;
  }
  for (int i = 0; i < Q; ++i)
    if (unknown & (1u << i)) g[i] = g[opp(i)] + T(6 * W[i] * (EX[i] * u[0] + EY[i] * u[1] + EZ[i] * u[2]));
  // Tangential correction: +r/2 and -r/2 on the two unknown diagonals of a tangential axis; where
  // a wall took one of them (edge node) the whole residual goes on the one left.
  const int px = at_min ? 7 : 9, mx = at_min ? 10 : 8, pz = at_min ? 15 : 18, mz = at_min ? 17 : 16;
  auto has = [&](int i) { return ((unknown >> i) & 1u) != 0; };
  auto correct = [&](int axis, int p, int m) {
    double j = 0;
    for (int i = 0; i < Q; ++i) j += component(i, axis) * double(g[i]);
    const double r = u[axis] - j;
    if (has(p) && has(m)) { g[p] += T(0.5 * r); g[m] -= T(0.5 * r); }
    else if (has(p)) g[p] += T(r);
    else if (has(m)) g[m] -= T(r);
  };
  correct(0, px, mx);
  correct(2, pz, mz);
  // Normal closure on the axis unknown (always unknown on an open face): the inlet imposes
  // rho0 u_y exactly (its density follows), the outlet imposes drho exactly (its u_y follows).
  const int ax = at_min ? 3 : 4;
  if (has(ax)) {
    double j = 0, rho = 0;
    for (int i = 0; i < Q; ++i) { j += EY[i] * double(g[i]); rho += double(g[i]); }
    if (at_min) g[ax] += T(u[1] - j);
    else g[ax] += T(drho_out_ - rho);
  }
}

template <class T>
void Lattice<T>::fluid_sweep() {
  const T wp = T(rates_.omega_plus), wm = T(rates_.omega_minus);
  const T fx = T(spec_.body_force.x), fy = T(spec_.body_force.y), fz = T(spec_.body_force.z);
  const bool force = fx != 0 || fy != 0 || fz != 0;
  if (spec_.collision == Collision::BGK) {
    if (force) sweep_with(FluidKernel<T, Collision::BGK, true>{wp, wm, fx, fy, fz});
    else sweep_with(FluidKernel<T, Collision::BGK, false>{wp, wm, fx, fy, fz});
  } else {
    if (force) sweep_with(FluidKernel<T, Collision::TRT, true>{wp, wm, fx, fy, fz});
    else sweep_with(FluidKernel<T, Collision::TRT, false>{wp, wm, fx, fy, fz});
  }
}

template <class T>
void Lattice<T>::finish_step() {
  if (pending_) fluid_sweep();
  std::swap(cur_, nxt_);
  ++steps_;
}

template <class T>
Moments<double> Lattice<T>::macroscopic(int x, int y, int z) const {
  T g[Q];
  gather(x, y, z, g);
  Moments<T> m = moments<T>(g, T(spec_.body_force.x), T(spec_.body_force.y), T(spec_.body_force.z));
  return {double(m.drho), double(m.ux), double(m.uy), double(m.uz)};
}

template <class T>
void Lattice<T>::set_reference_density(const std::vector<double>& d) {
  if (!d.empty() && d.size() != std::size_t(spec_.ny))
    throw std::invalid_argument("reference density has " + std::to_string(d.size()) + " layers, the lattice " +
                                std::to_string(spec_.ny));
  dref_ = d;
}

template <class T>
void Lattice<T>::shift_layer_density(const std::vector<double>& d) {
  const int nx = spec_.nx, ny = spec_.ny, nz = spec_.nz;
  if (d.size() != std::size_t(ny)) throw std::invalid_argument("layer density shift needs one value per layer");
#pragma omp parallel for collapse(2) schedule(static) if (ncell_ >= kParallelCells)
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y) {
      if (d[std::size_t(y)] == 0) continue;
      const std::size_t c0 = cell(0, y, z);
      for (int i = 0; i < Q; ++i) {
        T* p = cur_ + std::size_t(i) * stride_ + c0;
        const T s = T(W[i] * d[std::size_t(y)]);
#pragma omp simd
        for (int x = 0; x < nx; ++x) p[x] -= s;
      }
    }
}

template <class T>
void Lattice<T>::layer_mean_density(std::vector<double>& m) const {
  const int nx = spec_.nx, ny = spec_.ny, nz = spec_.nz;
  m.assign(std::size_t(ny), 0.0);
  double* out = m.data();
#pragma omp parallel for schedule(static) if (ncell_ >= kParallelCells)
  for (int y = 0; y < ny; ++y) {
    double s = 0;
    for (int z = 0; z < nz; ++z) {
      const std::size_t c0 = cell(0, y, z);
      for (int i = 0; i < Q; ++i) {
        const T* p = cur_ + std::size_t(i) * stride_ + c0;
        T r = 0;
#pragma omp simd reduction(+ : r)
        for (int x = 0; x < nx; ++x) r += p[x];
        s += double(r);
      }
    }
    out[y] = s / (double(nx) * nz);
  }
}

template <class T>
double Lattice<T>::plane_flux_y(int y) const {
  if (y < 0 || y > spec_.ny - 2) throw std::invalid_argument("plane_flux_y: y out of range");
  // A population heading out through a no-slip x/z face is bounced back to its own node and
  // does not cross the plane; through a free-slip or periodic face it does.
  auto crosses = [&](int x, int z, int i) {
    int xd = x + EX[i], zd = z + EZ[i];
    if (xd < 0 && spec_.bc[0] == Bc::NoSlip) return false;
    if (xd >= spec_.nx && spec_.bc[1] == Bc::NoSlip) return false;
    if (zd < 0 && spec_.bc[4] == Bc::NoSlip) return false;
    if (zd >= spec_.nz && spec_.bc[5] == Bc::NoSlip) return false;
    return true;
  };
  double sum = 0;
  for (int z = 0; z < spec_.nz; ++z)
    for (int x = 0; x < spec_.nx; ++x)
      for (int i = 0; i < Q; ++i) {
        if (EY[i] == 1 && crosses(x, z, i)) sum += double(post(i)[cell(x, y, z)]);
        if (EY[i] == -1 && crosses(x, z, i)) sum -= double(post(i)[cell(x, y + 1, z)]);
      }
  return sum;
}

template <class T>
double Lattice<T>::total_mass_deviation() const {
  double s = 0;
  for (int i = 0; i < Q; ++i) {
    const T* p = post(i);
#pragma omp parallel for reduction(+ : s) schedule(static) if (ncell_ >= kParallelCells)
    for (std::size_t c = 0; c < ncell_; ++c) s += double(p[c]);
  }
  return s;
}

template <class T>
double Lattice<T>::max_speed(std::size_t* where) const {
  auto speed2 = [this](std::size_t c) { return momentum2(c); };
  double m2 = 0;
#pragma omp parallel for simd reduction(max : m2) schedule(static) if (ncell_ >= kParallelCells)
  for (std::size_t c = 0; c < ncell_; ++c) {
    const double s2 = speed2(c);
    m2 = s2 > m2 ? s2 : m2;
  }
  if (where)
    for (std::size_t c = 0; c < ncell_; ++c)
      if (speed2(c) >= m2) { *where = c; break; }
  return std::sqrt(m2);
}

template <class T>
void Lattice<T>::export_state(std::vector<double>& g) const {
  g.resize(std::size_t(Q) * ncell_);
  for (int i = 0; i < Q; ++i)
    for (std::size_t c = 0; c < ncell_; ++c) g[std::size_t(i) * ncell_ + c] = double(post(i)[c]);
}

template <class T>
void Lattice<T>::import_state(const std::vector<double>& g, long long steps) {
  if (g.size() != std::size_t(Q) * ncell_)
    throw std::invalid_argument("lattice state holds " + std::to_string(g.size()) + " values, expected " +
                                std::to_string(std::size_t(Q) * ncell_));
  for (int i = 0; i < Q; ++i)
    for (std::size_t c = 0; c < ncell_; ++c) cur_[std::size_t(i) * stride_ + c] = T(g[std::size_t(i) * ncell_ + c]);
  steps_ = steps;
}

template class Lattice<float>;
template class Lattice<double>;

}  // namespace bedlab::lbm
