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
// memory. Storage S may be narrower than the arithmetic T (`--aa-storage float16`: IEEE half, the
// deviations g_i stored as they are, float arithmetic; Lehmann et al. 2022's FP16S without its
// scaling), which halves the bytes again.
#pragma once
#include <immintrin.h>
#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "lbm/collide.h"
#include "lbm/d3q19.h"

namespace bedlab::bench {

// IEEE binary16 storage (`--aa-storage float16`). GCC 12 converts _Float16 one value at a time
// without AVX512-FP16, so rows are converted to and from float buffers with the F16C / AVX-512
// conversions (16 values per instruction) around the float kernel.
struct Half {
  std::uint16_t bits;
};
inline void half_to_float(const Half* src, float* dst, int n) {
  int k = 0;
#ifdef __AVX512F__
  for (; k + 16 <= n; k += 16)
    _mm512_storeu_ps(dst + k, _mm512_cvtph_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + k))));
#endif
  for (; k < n; ++k) dst[k] = _cvtsh_ss(src[k].bits);
}
inline void float_to_half(const float* src, Half* dst, int n) {
  int k = 0;
#ifdef __AVX512F__
  for (; k + 16 <= n; k += 16)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + k), _mm512_cvtps_ph(_mm512_loadu_ps(src + k), _MM_FROUND_TO_NEAREST_INT));
#endif
  for (; k < n; ++k) dst[k].bits = _cvtss_sh(src[k], _MM_FROUND_TO_NEAREST_INT);
}
inline float to_float(Half h) { return _cvtsh_ss(h.bits); }
inline Half to_half(float x) { return Half{static_cast<std::uint16_t>(_cvtss_sh(x, _MM_FROUND_TO_NEAREST_INT))}; }

// What the benchmark needs of a lattice whatever its storage type.
class AaPattern {
 public:
  virtual ~AaPattern() = default;
  virtual void step() = 0;
  virtual void export_post_collision(std::vector<double>& g) const = 0;
  virtual std::size_t bytes_per_population() const = 0;
};

template <class T, class S = T>
class AaLattice : public AaPattern {
 public:
  AaLattice(int nx, int ny, int nz, lbm::RelaxRates rates, lbm::Collision collision)
      : nx_(nx), ny_(ny), nz_(nz), rates_(rates), collision_(collision) {
    if (nx < 3 || ny < 3 || nz < 3) throw std::invalid_argument("AaLattice: at least 3 cells per axis");
    ncell_ = std::size_t(nx) * ny * nz;
    constexpr std::size_t line = 64 / sizeof(S);
    stride_ = (ncell_ + line - 1) / line * line;
    mem_.reset(static_cast<S*>(std::aligned_alloc(64, std::size_t(lbm::Q) * stride_ * sizeof(S))));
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
      for (std::size_t c = 0; c < ncell_; ++c) slot(lbm::opp(i))[c] = store(T(g[std::size_t(i) * ncell_ + c]));
  }
  void export_post_collision(std::vector<double>& g) const override {
    if (steps_ % 2) throw std::logic_error("AaLattice: export at an odd step");
    g.resize(std::size_t(lbm::Q) * ncell_);
    for (int i = 0; i < lbm::Q; ++i)
      for (std::size_t c = 0; c < ncell_; ++c) g[std::size_t(i) * ncell_ + c] = double(load(slot(lbm::opp(i))[c]));
  }
  std::size_t bytes_per_population() const override { return sizeof(S); }

  void step() override {
    const bool odd = steps_ % 2 == 0;  // the first step (count 0 -> 1) is the odd one
    if (collision_ == lbm::Collision::BGK) odd ? sweep<true, lbm::Collision::BGK>() : sweep<false, lbm::Collision::BGK>();
    else odd ? sweep<true, lbm::Collision::TRT>() : sweep<false, lbm::Collision::TRT>();
    ++steps_;
  }

 private:
  S* slot(int i) { return mem_.get() + std::size_t(i) * stride_; }
  const S* slot(int i) const { return mem_.get() + std::size_t(i) * stride_; }
  int wrap(int v, int n) const { return v < 0 ? v + n : (v >= n ? v - n : v); }
  static constexpr bool kHalf = std::is_same_v<S, Half>;
  static T load(S v) {
    if constexpr (kHalf) return to_float(v);
    else return T(v);
  }
  static S store(T v) {
    if constexpr (kHalf) return to_half(v);
    else return S(v);
  }

  // The two wrapped x-edge nodes of a row on an odd step (the interior runs with constant offsets).
  template <lbm::Collision C>
  void edges(S* const* rd, S* const* wr, const int* sx, T wp, T wm) const {
    T g[lbm::Q];
    for (int x : {0, nx_ - 1}) {
      for (int i = 0; i < lbm::Q; ++i) g[i] = load(rd[i][wrap(x - sx[i], nx_)]);
      lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
      for (int i = 0; i < lbm::Q; ++i) wr[i][wrap(x + sx[i], nx_)] = store(g[i]);
    }
  }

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
        S* rd[Q];
        S* wr[Q];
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
        if constexpr (kHalf) {  // the row through float buffers (interior x on odd steps)
          const int x0 = Odd ? 1 : 0, n = Odd ? nx - 2 : nx;
          std::vector<float>& buf = row_buffer(std::size_t(Q) * std::size_t(nx));
          for (int i = 0; i < Q; ++i) half_to_float(rd[i] - sx[i] + x0, buf.data() + std::size_t(i) * nx, n);
          float* __restrict b = buf.data();
#pragma omp simd
          for (int k = 0; k < n; ++k) {
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) g[i] = b[i * nx + k];
            lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) b[i * nx + k] = g[i];
          }
          for (int i = 0; i < Q; ++i) float_to_half(buf.data() + std::size_t(i) * nx, wr[i] + sx[i] + x0, n);
          if (Odd) edges<C>(rd, wr, sx, wp, wm);
        } else if (Odd) {
          S* __restrict r[Q];
          S* __restrict w[Q];
          for (int i = 0; i < Q; ++i) { r[i] = rd[i] - sx[i]; w[i] = wr[i] + sx[i]; }
#pragma omp simd
          for (int x = 1; x < nx - 1; ++x) {
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) g[i] = T(r[i][x]);
            lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) w[i][x] = S(g[i]);
          }
          edges<C>(rd, wr, sx, wp, wm);
        } else {
          S* __restrict r[Q];
          S* __restrict w[Q];
          for (int i = 0; i < Q; ++i) { r[i] = rd[i]; w[i] = wr[i]; }
#pragma omp simd
          for (int x = 0; x < nx; ++x) {
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) g[i] = T(r[i][x]);
            lbm::relax<T, C, false>(g, wp, wm, T(0), T(0), T(0));
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i) w[i][x] = S(g[i]);
          }
        }
      }
  }

  static std::vector<float>& row_buffer(std::size_t n) {
    thread_local std::vector<float> b;
    if (b.size() < n) b.resize(n);
    return b;
  }
  struct Free {
    void operator()(S* p) const { std::free(p); }
  };
  int nx_, ny_, nz_;
  lbm::RelaxRates rates_;
  lbm::Collision collision_;
  std::size_t ncell_ = 0, stride_ = 0;
  long long steps_ = 0;
  std::unique_ptr<S, Free> mem_;
};

}  // namespace bedlab::bench
