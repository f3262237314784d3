// Per-cube solid-fraction kernels of the solid map (formulas in solid_map.h): the closed form,
// its AVX-512 run along a chord, and the sub-cell sampling. Inline, for SolidMapper::build and
// cube_fraction only.
#pragma once
#include <algorithm>
#include <cmath>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bedlab::lbm::solid_kernels {

// The closed form of cube_fraction (solid_map.h); < 0 when the cube may cut the surface but the
// method is sampling (the caller samples then).
inline __attribute__((always_inline)) double cube_fraction_closed(double dx, double dy, double dz, double r,
                                                                  bool closed) {
  constexpr double kHalfDiag = 0.8660254037844386;  // sqrt(3)/2
  const double d2 = dx * dx + dy * dy + dz * dz;
  // Cubes entirely outside / inside first, without the square root (most of a bounding box).
  if (d2 >= (r + kHalfDiag) * (r + kHalfDiag)) return 0;
  if (r > kHalfDiag && d2 <= (r - kHalfDiag) * (r - kHalfDiag)) return 1;
  const double d = std::sqrt(d2);
  if (d >= r + kHalfDiag) return 0;
  if (d <= r - kHalfDiag) return 1;
  if (!closed) return -1;
  double w = d > 1e-12 ? (std::abs(dx) + std::abs(dy) + std::abs(dz)) / d : 1.0;
  // The ramp over a curved surface adds 4 pi r (w/2)^2 / 3 of volume; the shift w^2 / (12 r)
  // of the surface removes it.
  return std::clamp((r - w * w / (12 * r) - d) / w + 0.5, 0.0, 1.0);
}

// cube_fraction_closed (closed form) of the n consecutive cubes i0 .. i0 + n - 1 along x of one
// particle's chord in a row (x offset i + 1/2 - cx, as in the scalar loop). AVX-512: 8 cubes at a
// time without branches, the square root and divisions of every lane being cheaper than the
// mispredicted branches of the scalar classification; the operations are those GCC emits for the
// scalar form with GCC 12 -march=native (d2 = fma(dx, dx, dy^2) + dz^2, the rest unfused), so the
// values are the same (checked node by node against the scalar form on the Table 1 bed, N = 4 .. 8).
// Classify: only the classes, 0 (outside), 1 (inside) or -1 (may cut the surface: sampled); a cube
// that a rounding difference moves between classes lies where the samples all agree with the class.
template <bool Classify = false>
inline void chord_fractions(int i0, double cx, double dy, double dz, double r, int n, double* __restrict e) {
#if defined(__AVX512F__)
  constexpr double kHalfDiag = 0.8660254037844386;
  const __m512d half = _mm512_set1_pd(0.5), one = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  const __m512d vcx = _mm512_set1_pd(cx), dy2 = _mm512_set1_pd(dy * dy), dz2 = _mm512_set1_pd(dz * dz);
  const __m512d ady = _mm512_set1_pd(std::abs(dy)), adz = _mm512_set1_pd(std::abs(dz));
  const __m512d vr = _mm512_set1_pd(r), r12 = _mm512_set1_pd(12 * r), tiny = _mm512_set1_pd(1e-12);
  const double ro = r + kHalfDiag, ri = r - kHalfDiag;
  const __m512d vro = _mm512_set1_pd(ro), vri = _mm512_set1_pd(ri), ro2 = _mm512_set1_pd(ro * ro),
                ri2 = _mm512_set1_pd(ri * ri);
  const __mmask8 big = r > kHalfDiag ? 0xFF : 0;
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int k = 0; k < n; k += 8) {
    const __mmask8 lanes = n - k >= 8 ? __mmask8(0xFF) : __mmask8((1u << (n - k)) - 1);
    const __m512d xi = _mm512_maskz_cvtepi32_pd(0xFF, _mm256_add_epi32(_mm256_set1_epi32(i0 + k), iota));
    const __m512d dx = _mm512_sub_pd(_mm512_add_pd(xi, half), vcx);
    const __m512d d2 = _mm512_add_pd(_mm512_fmadd_pd(dx, dx, dy2), dz2);
    const __m512d d = _mm512_maskz_sqrt_pd(0xFF, d2);  // (maskz: GCC 12 warns on the unmasked forms)
    const __m512d sum = _mm512_add_pd(_mm512_add_pd(_mm512_abs_pd(dx), ady), adz);
    const __m512d w = _mm512_mask_div_pd(one, _mm512_cmp_pd_mask(d, tiny, _CMP_GT_OQ), sum, d);
    const __m512d shift = _mm512_div_pd(_mm512_mul_pd(w, w), r12);
    const __m512d u = _mm512_add_pd(_mm512_div_pd(_mm512_sub_pd(_mm512_sub_pd(vr, shift), d), w), half);
    __m512d v = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(one, u, _CMP_LT_OQ), u, one);  // clamp(u, 0, 1)
    v = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(u, zero, _CMP_LT_OQ), v, zero);
    if constexpr (Classify) v = _mm512_set1_pd(-1.0);
    const __mmask8 out = _mm512_cmp_pd_mask(d2, ro2, _CMP_GE_OQ) | _mm512_cmp_pd_mask(d, vro, _CMP_GE_OQ);
    const __mmask8 in = (big & _mm512_cmp_pd_mask(d2, ri2, _CMP_LE_OQ)) | _mm512_cmp_pd_mask(d, vri, _CMP_LE_OQ);
    v = _mm512_mask_blend_pd(out, _mm512_mask_blend_pd(in, v, one), zero);
    _mm512_mask_storeu_pd(e + k, lanes, v);
  }
#else
  for (int k = 0; k < n; ++k) e[k] = cube_fraction_closed(double(i0 + k) + 0.5 - cx, dy, dz, r, !Classify);
#endif
}

// Sub-cell sampling (solid_map.h), written with explicit fused multiply-adds: sample (i, j, k) of
// the cube at offset (dx, dy, dz) sits at p = offset - 1/2 + (index + 1/2) h, h = 1/s, and is inside
// when px^2 + (py^2 + pz^2) <= r^2, evaluated as fma(px, px, fma(py, py, pz * pz)) with
// px = fma(i + 1/2, h, dx - 1/2) (the form GCC -O3 -march=native gives the plain expression, so
// the counts match it bit for bit). The s^2 values a_jk = py_j^2 + pz_k^2 depend only on the row
// and the particle, so a row entry computes them once and each cube costs s^3 vector compares.
inline void sample_plane(double dy, double dz, int s, double* __restrict a) {
  const double h = 1.0 / s, dym = dy - 0.5, dzm = dz - 0.5;
  for (int k = 0; k < s; ++k) {
    const double pz = std::fma(k + 0.5, h, dzm), pz2 = pz * pz;
    for (int j = 0; j < s; ++j) {
      const double py = std::fma(j + 0.5, h, dym);
      a[k * s + j] = std::fma(py, py, pz2);
    }
  }
}

// Samples of the cube at x offset dx inside the sphere (r2 = r * r), with a from sample_plane().
inline int sample_count(double dx, const double* __restrict a, int s, double r2) {
  const double h = 1.0 / s, dxm = dx - 0.5;
  const int ss = s * s;
  int inside = 0;
  for (int i = 0; i < s; ++i) {
    const double px = std::fma(i + 0.5, h, dxm);
#pragma omp simd reduction(+ : inside)
    for (int q = 0; q < ss; ++q) inside += std::fma(px, px, a[q]) <= r2 ? 1 : 0;
  }
  return inside;
}

inline double sampled_fraction(int inside, int s) { return double(inside) / (double(s) * s * s); }

}  // namespace bedlab::lbm::solid_kernels
