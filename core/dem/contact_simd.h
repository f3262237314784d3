// The contact law of contact_law.h on 8 contacts at once (AVX-512, doubles), for the pair
// kernel: the same operations in the same order as contact_force(), lane by lane, with
// selects for its branches, so a contact's result does not depend on which 7 others share
// its vector. Compiled only where the target has AVX-512F (kAvx512).
#pragma once
#include "dem/contact_law.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#define BEDLAB_DEM_AVX512 1
#endif

namespace bedlab::dem {

#if defined(BEDLAB_DEM_AVX512)
constexpr bool kAvx512 = true;

namespace simd {
using D = __m512d;
using M = __mmask8;
inline D set1(double v) { return _mm512_set1_pd(v); }
inline D add(D a, D b) { return _mm512_add_pd(a, b); }
inline D sub(D a, D b) { return _mm512_sub_pd(a, b); }
inline D mul(D a, D b) { return _mm512_mul_pd(a, b); }
inline D div(D a, D b) { return _mm512_div_pd(a, b); }
inline D sqrt(D a) { return _mm512_sqrt_pd(a); }
inline D sel(M m, D yes, D no) { return _mm512_mask_blend_pd(m, no, yes); }
inline M gt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
inline M lt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }

struct V3 {
  D x, y, z;
};
inline V3 add(const V3& a, const V3& b) { return {add(a.x, b.x), add(a.y, b.y), add(a.z, b.z)}; }
inline V3 sub(const V3& a, const V3& b) { return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)}; }
inline V3 scale(D s, const V3& a) { return {mul(s, a.x), mul(s, a.y), mul(s, a.z)}; }
// dot as Vec3's: a.x * b.x + a.y * b.y + a.z * b.z, left to right
inline D dot(const V3& a, const V3& b) { return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z)); }
inline V3 cross(const V3& a, const V3& b) {
  return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)), sub(mul(a.x, b.y), mul(a.y, b.x))};
}
// Gathers of Vec3 arrays (3 doubles each) at 8 indices, masked lanes left 0.
inline V3 gather3(M m, __m256i idx, const Vec3* base) {
  const __m256i i3 = _mm256_add_epi32(_mm256_add_epi32(idx, idx), idx);
  const double* b = &base->x;
  const D z = _mm512_setzero_pd();
  return {_mm512_mask_i32gather_pd(z, m, i3, b, 8), _mm512_mask_i32gather_pd(z, m, i3, b + 1, 8),
          _mm512_mask_i32gather_pd(z, m, i3, b + 2, 8)};
}
inline D gather1(M m, __m256i idx, const double* base) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, idx, base, 8);
}

// contact_force<Friction, Rotation, TangentialDashpot> on 8 lanes. n: unit normal, delta:
// overlap, dv = v_i - v_j, wi/wj: angular velocities, cn/ct: damping coefficients, shear
// (in/out). Outputs f (force on i) and n_cross_ft.
template <bool Friction, bool Rotation, bool TangentialDashpot>
inline void contact_force8(const ContactParams& c, const V3& n, D delta, D ri, D rj, const V3& dv, const V3& wi,
                           const V3& wj, D cn, D ct, V3& shear, double dt, V3& f, V3& n_cross_ft) {
  const D zero = _mm512_setzero_pd(), one = set1(1.0);
  const D vn = dot(dv, n);
  const D fn_el = mul(set1(c.kn), delta);
  D fn = sub(fn_el, mul(cn, vn));
  fn = sel(gt(fn, zero), fn, zero);
  f = scale(fn, n);
  if constexpr (Friction) {
    V3 vr = dv;
    if constexpr (Rotation) vr = sub(vr, cross(add(scale(ri, wi), scale(rj, wj)), n));
    const V3 vt = sub(vr, scale(dot(vr, n), n));
    V3 s = shear;
    const D s2 = dot(s, s);
    s = sub(s, scale(dot(s, n), n));
    const D p2 = dot(s, s);
    const M pp = gt(p2, zero);
    s = scale(sel(pp, sqrt(div(s2, sel(pp, p2, one))), zero), s);
    s = add(s, scale(set1(dt), vt));
    const D mkt = set1(-c.kt);
    V3 ft = scale(mkt, s);
    if constexpr (TangentialDashpot) ft = sub(ft, scale(ct, vt));
    const D cap = mul(set1(c.mu), fn_el);
    const D ft2 = dot(ft, ft);
    const M slide = gt(ft2, mul(cap, cap));
    // (no lane sliding, as in most steps of a resting bed: the factor is 1 without the division)
    const D fac = slide ? sel(slide, div(cap, sqrt(sel(slide, ft2, one))), one) : one;
    ft = scale(fac, ft);
    if constexpr (TangentialDashpot) {
      const D sl2 = dot(s, s);
      const M sp = slide & gt(sl2, zero);
      if (sp) s = scale(sel(sp, div(cap, mul(set1(c.kt), sqrt(sel(sp, sl2, one)))), one), s);
    } else {
      s = scale(fac, s);
    }
    shear = s;
    f = add(f, ft);
    n_cross_ft = cross(n, ft);
  }
  (void)ri; (void)rj; (void)wi; (void)wj; (void)ct; (void)dt;
}
}  // namespace simd
#else
constexpr bool kAvx512 = false;
#endif

}  // namespace bedlab::dem
