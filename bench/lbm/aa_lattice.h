// The AA streaming pattern (Bailey et al. 2009, "Accelerating lattice Boltzmann fluid flow
// simulations using graphics processors"): one copy of the populations, updated in place, tried
// against the two-lattice sweep of core/lbm (lattice.h) on the periodic fluid box of `bench lbm
// --cube N --aa`. Not used by the solver.
//
// Storage: structure of arrays A[i][c], one copy. With e_i the D3Q19 velocities and opp(i) = -i:
//   odd step (the first):  g_i = A[opp(i)][c - e_i]   relax   A[i][c + e_i] = g_i'
//   even step:             g_i = A[i][c]              relax   A[opp(i)][c] = g_i'
// Each node reads and writes the same 19 slots in both steps, so the update is in place without
// races, and every step is a pull of the neighbours' post-collision populations, as in the
// two-lattice sweep. After an even number of steps A[opp(i)][c] holds the post-collision g_i(c)
// that Lattice<T> stores at cur[i][c]; the per-node collision is collide.h's relax(), so the two
// agree to round-off (test AaPattern.EqualsTheTwoLatticeSweepToRoundOff).
// Memory traffic per node update: 19 loads and 19 stores (the stores hit lines just loaded: no
// write-allocate), the same bytes as the two-lattice sweep with non-temporal stores, in half the
// memory.
#pragma once
#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

#include "lbm/collide.h"
#include "lbm/d3q19.h"

namespace bedlab::bench {

template <class T>
class AaLattice {
 public:
  AaLattice(int nx, int ny, int nz, lbm::RelaxRates rates, lbm::Collision collision)
      : nx_(nx), ny_(ny), nz_(nz), rates_(rates), collision_(collision) {
    if (nx < 3 || ny < 3 || nz < 3) throw std::invalid_argument("AaLattice: at least 3 cells per axis");
    ncell_ = std::size_t(nx) * ny * nz;
    constexpr std::size_t line = 64 / sizeof(T);
    stride_ = (ncell_ + line - 1) / line * line;
    mem_.reset(static_cast<T*>(std::aligned_alloc(64, std::size_t(lbm::Q) * stride_ * sizeof(T))));
    if (!mem_) throw std::bad_alloc();
  }
  std::size_t cells() const { return ncell_; }
  std::size_t cell(int x, int y, int z) const { return (std::size_t(z) * ny_ + y) * nx_ + x; }
  long long steps() const { return steps_; }

  // Sets the post-collision state g_i(c) (the two-lattice layout of Lattice::export_state:
  // value i * cells() + c). Only at an even step count.
  void import_post_collision(const std::vector<double>& g) {
    if (steps_ % 2) throw std::logic_error("AaLattice: import at an odd step");
    for (int i = 0; i < lbm::Q; ++i)
      for (std::size_t c = 0; c < ncell_; ++c) slot(lbm::opp(i))[c] = T(g[std::size_t(i) * ncell_ + c]);
  }
  void export_post_collision(std::vector<double>& g) const {
    if (steps_ % 2) throw std::logic_error("AaLattice: export at an odd step");
    g.resize(std::size_t(lbm::Q) * ncell_);
    for (int i = 0; i < lbm::Q; ++i)
      for (std::size_t c = 0; c < ncell_; ++c) g[std::size_t(i) * ncell_ + c] = double(slot(lbm::opp(i))[c]);
  }

  void step() {
    const bool odd = steps_ % 2 == 0;  // the first step (count 0 -> 1) is the odd one
    if (collision_ == lbm::Collision::BGK) odd ? sweep<true, lbm::Collision::BGK>() : sweep<false, lbm::Collision::BGK>();
    else odd ? sweep<true, lbm::Collision::TRT>() : sweep<false, lbm::Collision::TRT>();
    ++steps_;
  }

 private:
  T* slot(int i) { return mem_.get() + std::size_t(i) * stride_; }
  const T* slot(int i) const { return mem_.get() + std::size_t(i) * stride_; }
  int wrap(int v, int n) const { return v < 0 ? v + n : (v >= n ? v - n : v); }

  template <bool Odd, lbm::Collision C>
  void sweep() {
    using lbm::Q;
    const T wp = T(rates_.omega_plus), wm = T(rates_.omega_minus);
    const int nx = nx_, ny = ny_, nz = nz_;
#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        // Row pointers: odd step reads slot opp(i) of row (y, z) - e_i, writes slot i of row + e_i;
        // even step reads slot i, writes slot opp(i) of the row itself. x offsets -e_x / +e_x.
        T* rd[Q];
        T* wr[Q];
        int sx[Q];
        for (int i = 0; i < Q; ++i) {
          const int ex = lbm::EX[i], ey = lbm::EY[i], ez = lbm::EZ[i];
          if (Odd) {
            rd[i] = slot(lbm::opp(i)) + cell(0, wrap(y - ey, ny), wrap(z - ez, nz));
            wr[i] = slot(i) + cell(0, wrap(y + ey, ny), wrap(z + ez, nz));
            sx[i] = ex;
          } else {
            rd[i] = slot(i) + cell(0, y, z);
            wr[i] = slot(lbm::opp(i)) + cell(0, y, z);
            sx[i] = 0;
          }
        }
        T g[Q];
        // Interior x: constant offsets, vectorised. Odd: g_i = rd_i[x - e_x], wr_i[x + e_x] = g_i'.
        if (Odd) {
          T* __restrict r[Q];
          T* __restrict w[Q];
          for (int i = 0; i < Q; ++i) { r[i] = rd[i] - sx[i]; w[i] = wr[i] + sx[i]; }
#pragma omp simd
          for (int x = 1; x < nx - 1; ++x) {
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) g[i] = r[i][x];
            lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) w[i][x] = g[i];
          }
          for (int x : {0, nx - 1}) {  // the x edges wrap
            for (int i = 0; i < Q; ++i) g[i] = rd[i][wrap(x - sx[i], nx)];
            lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
            for (int i = 0; i < Q; ++i) wr[i][wrap(x + sx[i], nx)] = g[i];
          }
        } else {
          T* __restrict r[Q];
          T* __restrict w[Q];
          for (int i = 0; i < Q; ++i) { r[i] = rd[i]; w[i] = wr[i]; }
#pragma omp simd
          for (int x = 0; x < nx; ++x) {
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) g[i] = r[i][x];
            lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) w[i][x] = g[i];
          }
        }
      }
  }

  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  int nx_, ny_, nz_;
  lbm::RelaxRates rates_;
  lbm::Collision collision_;
  std::size_t ncell_ = 0, stride_ = 0;
  long long steps_ = 0;
  std::unique_ptr<T, Free> mem_;
};

}  // namespace bedlab::bench
