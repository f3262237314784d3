// The fused pull stream-collide sweep of Lattice<T>, generic in the per-node kernel (lattice.cpp
// instantiates it with the fluid kernel, psm.cpp with the partially-saturated one).
//
// A kernel K provides
//   void run(const T* src, T* dst, std::size_t dstride, int n, const std::ptrdiff_t* off,
//            std::size_t c0, int lo, int hi, const T* add) const;
//       cells c0 .. c0 + n - 1 (n <= kSweepChunk<T>) of one pull class: g_i = src[k + off_i]
//       (+ add[i], the row's reference-density source, when add is not null; lattice.h),
//       collide, dst[i * dstride + k] = g_i. Lanes outside [lo, hi) may belong to another row
//       (their populations are dropped); side outputs (node moments) only for lanes in [lo, hi).
//   void node(T* g, std::size_t c) const;   one node c, g gathered with every boundary rule, in place.
//   void row_begin(std::size_t rb) const; void row_end() const;   around every row (first cell rb),
//       on the thread that runs it (per-row inputs / outputs of a kernel).
// Rows: every row (y, z) goes through run() in whole 64-byte lines with the interior offsets of
// its class (a row at a y/z face has its own class), then its two x-edge nodes are recomputed by
// node() (their own class), so run() never needs a remainder loop; Zou-He rows go through node().
#pragma once
#include <algorithm>
#include <cstdint>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "lbm/lattice.h"

namespace bedlab::lbm {

// Cells per buffered chunk of a row (19 x 64 x 8 B = 9.7 kB of L1 for double, 19 x 256 x 4 B = 19.5 kB
// for float; measured best on cube 256, 1 thread: double 64 > 128 cells, float 256 > 128).
template <class T>
constexpr int kSweepChunk = sizeof(T) == 8 ? 64 : 256;

namespace detail {

// dst[0, n) = buf[0, n); whole aligned 64-byte lines with non-temporal stores.
template <class T>
inline void stream_copy(T* __restrict dst, const T* __restrict buf, int n) {
  int k = 0;
#if defined(__AVX512F__)
  constexpr int V = 64 / int(sizeof(T));
  while (k < n && (reinterpret_cast<std::uintptr_t>(dst + k) & 63u) != 0) { dst[k] = buf[k]; ++k; }
  for (; k + V <= n; k += V) {
    if constexpr (sizeof(T) == 8) _mm512_stream_pd(reinterpret_cast<double*>(dst + k), _mm512_loadu_pd(buf + k));
    else _mm512_stream_ps(reinterpret_cast<float*>(dst + k), _mm512_loadu_ps(buf + k));
  }
#endif
  for (; k < n; ++k) dst[k] = buf[k];
}

inline void store_fence() {
#if defined(__AVX512F__)
  _mm_sfence();
#endif
}

// Fused pull stream + collide of n consecutive fluid cells: g_i(c) = src[c + off_i]. Branch-free
// body, vectorised by `omp simd`.
template <class T, Collision C, bool F, bool A = false>
__attribute__((noinline)) void fluid_run(const T* __restrict src, T* __restrict dst, std::size_t dstride, int n,
                                         const std::ptrdiff_t* __restrict offs, T wp, T wm, T fx, T fy, T fz,
                                         const T* __restrict add = nullptr) {
  std::ptrdiff_t o[Q];
  T ad[Q];
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    o[i] = offs[i];
    ad[i] = A ? add[i] : T(0);
  }
  // g is declared outside the loop on purpose: an array declared inside an `omp simd` body becomes
  // an "omp simd array" that GCC 12 cannot vectorise ("no vectype"); outside, SRA turns it into
  // 19 scalars after the unrolling.
  T g[Q];
#pragma omp simd
  for (int k = 0; k < n; ++k) {
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) g[i] = A ? src[k + o[i]] + ad[i] : src[k + o[i]];
    relax<T, C, F>(g, wp, wm, fx, fy, fz);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) dst[i * dstride + k] = g[i];
  }
}

}  // namespace detail

template <class T, Collision C, bool F>
struct FluidKernel {
  T wp, wm, fx, fy, fz;
  void run(const T* src, T* dst, std::size_t dstride, int n, const std::ptrdiff_t* off, std::size_t, int, int,
           const T* add) const {
    if (add) detail::fluid_run<T, C, F, true>(src, dst, dstride, n, off, wp, wm, fx, fy, fz, add);
    else detail::fluid_run<T, C, F>(src, dst, dstride, n, off, wp, wm, fx, fy, fz);
  }
  void node(T* g, std::size_t) const { relax<T, C, F>(g, wp, wm, fx, fy, fz); }
  void row_begin(std::size_t) const {}
  void row_end() const {}
};

template <class T>
template <class K>
void Lattice<T>::node_to(const K& kern, std::size_t c, const PullClass& pc, bool at_min, T* out,
                         std::size_t ostride, const T* add) const {
  T g[Q];
  if (add)
    for (int i = 0; i < Q; ++i) g[i] = cur_[std::ptrdiff_t(c) + pc.off[i]] + add[i];
  else
    for (int i = 0; i < Q; ++i) g[i] = cur_[std::ptrdiff_t(c) + pc.off[i]];
  if (pc.open) zou_he(g, pc.open, at_min);
  kern.node(g, c);
  for (int i = 0; i < Q; ++i) out[std::size_t(i) * ostride] = g[i];
}

template <class T>
template <class Kern>
void Lattice<T>::sweep_with(const Kern& kern) {
  pending_ = false;
  const int nx = spec_.nx, ny = spec_.ny, nz = spec_.nz;
  // Non-temporal stores only where every row is whole 64-byte lines: a row that starts or ends
  // inside a line shares it with the next row, and a line written partly by plain and partly by
  // streaming stores costs more than the write-allocate saved (cube 130, float, 1 thread: 40 MLUPS
  // streamed against 77 plain; 128: 84 either way).
  const bool nt = nt_stores_ && nx % int(64 / sizeof(T)) == 0;
  const T* __restrict cur = cur_;
  T* __restrict nxt = nxt_;
  const std::size_t stride = stride_;
  const bool planned = !plan_.empty();
#pragma omp parallel if (ncell_ >= kParallelCells)
  {
    constexpr int K = kSweepChunk<T>;
    constexpr std::size_t V = 64 / sizeof(T);  // cells per 64-byte line
    alignas(64) T buf[Q * K];
    auto row = [&](int z, int y) {
      const std::size_t rb = cell(0, y, z), re = rb + nx;
      const PullClass& mid = pull_class(1, y, z);
      const PullClass& lo = pull_class(0, y, z);
      const PullClass& hi = pull_class(nx - 1, y, z);
      kern.row_begin(rb);
      // The row's reference-density sources (lattice.h), one per pull class, or none.
      T am[Q], al[Q], ah[Q];
      const bool src = pull_source(mid, y, am);
      if (src) { pull_source(lo, y, al); pull_source(hi, y, ah); }
      const T* sm = src ? am : nullptr;
      const T* sl = src ? al : nullptr;
      const T* sh = src ? ah : nullptr;
      if (mid.open) {  // Zou-He row
        node_to(kern, rb, lo, y == 0, nxt + rb, stride, sl);
        for (std::size_t c = rb + 1; c < re - 1; ++c) node_to(kern, c, mid, y == 0, nxt + c, stride, sm);
        node_to(kern, re - 1, hi, y == 0, nxt + re - 1, stride, sh);
        kern.row_end();
        return;
      }
      if (!nt) {  // the row with the interior offsets straight into the next copy, then the x edges again
        for (std::size_t c = rb; c < re; c += K) {
          const int m = int(std::min<std::size_t>(K, re - c));
          kern.run(cur + c, nxt + c, stride, m, mid.off, c, 0, m, sm);
        }
        node_to(kern, rb, lo, false, nxt + rb, stride, sl);
        node_to(kern, re - 1, hi, false, nxt + re - 1, stride, sh);
        kern.row_end();
        return;
      }
      // Whole 64-byte lines through run() (lanes outside the row are computed and dropped), the
      // two x-edge nodes recomputed into the buffer, then the row's part of the buffer streamed
      // out (full aligned lines non-temporal).
      const std::size_t end = (re + V - 1) / V * V;
      for (std::size_t c = rb / V * V; c < end; c += K) {
        const std::size_t e = std::min(end, c + K);
        const std::size_t s0 = std::max(c, rb), s1 = std::min(e, re);
        kern.run(cur + c, buf, K, int(e - c), mid.off, c, int(s0 - c), int(s1 - c), sm);
        if (rb >= c && rb < e) node_to(kern, rb, lo, false, buf + (rb - c), K, sl);
        if (re - 1 >= c && re - 1 < e) node_to(kern, re - 1, hi, false, buf + (re - 1 - c), K, sh);
        for (int i = 0; i < Q; ++i)
          detail::stream_copy(nxt + std::size_t(i) * stride + s0, buf + i * K + (s0 - c), int(s1 - s0));
      }
      kern.row_end();
    };
    if (!planned) {
#pragma omp for collapse(2) schedule(static)
      for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y) row(z, y);
    } else {
      // A sweep plan (set_sweep_plan): each stage's rows, then its after() on the master thread.
      for (const SweepStage& stage : plan_) {
        for (const RowBox& b : stage.rows) {
#pragma omp for collapse(2) schedule(static)
          for (int z = b.z0; z < b.z1; ++z)
            for (int y = b.y0; y < b.y1; ++y) row(z, y);
        }
        if (stage.after) {
          detail::store_fence();  // this thread's streamed rows are visible before after() reads them
#pragma omp barrier
#pragma omp master
          stage.after();
        }
      }
    }
    detail::store_fence();
  }
}

}  // namespace bedlab::lbm
