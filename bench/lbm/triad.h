// In-process STREAM-like triad a[i] = b[i] + s c[i] over arrays far larger than the caches, with
// the benchmark's thread count, so that `bench lbm` can state its kernel's traffic as a fraction
// of the memory bandwidth measured in the same run (the same idea as shared/peers/lbm/stream.c).
#pragma once
#include <cstddef>

namespace bedlab::bench {

struct TriadResult {
  double plain_GB_per_s = 0;  // STREAM counting: 3 x 8 B per element (the write-allocate not counted)
  double plain_wa_GB_per_s = 0;  // the same run counting the write-allocate read (4 x 8 B)
  double nt_GB_per_s = 0;     // non-temporal stores (no write-allocate; 3 x 8 B), where AVX-512 is compiled in
};

// Best of `reps` passes over three arrays of n doubles (n = 2^25: 256 MiB each by default).
TriadResult measure_triad(std::size_t n = std::size_t(1) << 25, int reps = 4);

}  // namespace bedlab::bench
