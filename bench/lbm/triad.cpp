// STREAM-like triad (see triad.h).
#include "triad.h"

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bedlab::bench {
namespace {
struct FreeDel {
  void operator()(double* p) const { std::free(p); }
};
using Buf = std::unique_ptr<double[], FreeDel>;
Buf alloc(std::size_t n) {
  return Buf(static_cast<double*>(std::aligned_alloc(64, (n * sizeof(double) + 63) / 64 * 64)));
}
}  // namespace

TriadResult measure_triad(std::size_t n, int reps) {
  n = n / 8 * 8;
  Buf a = alloc(n), b = alloc(n), c = alloc(n);
  TriadResult r;
  if (!a || !b || !c) return r;
  double* __restrict pa = a.get();
  const double* __restrict pb = b.get();
  const double* __restrict pc = c.get();
  const long long m = (long long)n;
#pragma omp parallel for schedule(static)
  for (long long i = 0; i < m; ++i) {  // first touch by the threads that use the pages
    a[std::size_t(i)] = 1.0;
    b[std::size_t(i)] = 2.0;
    c[std::size_t(i)] = 0.5;
  }
  const double s = 3.0;
  double best_plain = 1e30, best_nt = 1e30;
  for (int k = 0; k < reps; ++k) {
    double t = omp_get_wtime();
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < m; ++i) pa[i] = pb[i] + s * pc[i];
    best_plain = std::min(best_plain, omp_get_wtime() - t);
#if defined(__AVX512F__)
    t = omp_get_wtime();
    const __m512d vs = _mm512_set1_pd(s);
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < m; i += 8)
      _mm512_stream_pd(pa + i, _mm512_fmadd_pd(vs, _mm512_load_pd(pc + i), _mm512_load_pd(pb + i)));
    _mm_sfence();
    best_nt = std::min(best_nt, omp_get_wtime() - t);
#endif
  }
  const double bytes = 8.0 * double(n);
  r.plain_GB_per_s = 3 * bytes / best_plain / 1e9;
  r.plain_wa_GB_per_s = 4 * bytes / best_plain / 1e9;
  if (best_nt < 1e30) r.nt_GB_per_s = 3 * bytes / best_nt / 1e9;
  return r;
}

}  // namespace bedlab::bench
