// When per-particle loops go parallel: below kMinParallel particles one thread is faster (a
// fork/join costs microseconds, far more when the cores are shared), so loops use
// `if (parallel(n))`. Shared by the DEM and the gas models' coupling.
#pragma once
#include <omp.h>

namespace bedlab::loops {

constexpr long kMinParallel = 2048;
inline bool parallel(long n) { return n >= kMinParallel; }
// Threads the particle kernels use for n particles (1 for small systems).
inline int kernel_threads(long n) { return parallel(n) ? omp_get_max_threads() : 1; }

}  // namespace bedlab::loops
