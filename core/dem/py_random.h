// Mersenne Twister MT19937 seeded exactly like CPython's random.seed(int), with random() and
// uniform(a, b) as CPython computes them. With it the "lattice" packing reproduces the peers'
// gen_data.py (random.seed(20240607), d = uniform(...), then 3 velocity components) bit for bit,
// so the LAMMPS comparison starts from the identical initial state.
#pragma once
#include <array>
#include <cstdint>

namespace bedlab::dem {

class PyRandom {
 public:
  explicit PyRandom(std::uint64_t seed) { seed_int(seed); }

  // CPython random_random(): 53-bit double in [0, 1) from two 32-bit outputs.
  double random() {
    const std::uint32_t a = next() >> 5, b = next() >> 6;
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
  }
  // CPython Random.uniform: a + (b - a) * random().
  double uniform(double a, double b) { return a + (b - a) * random(); }

 private:
  static constexpr int N = 624, M = 397;
  void init_genrand(std::uint32_t s) {
    mt_[0] = s;
    for (int i = 1; i < N; ++i) mt_[i] = 1812433253u * (mt_[i - 1] ^ (mt_[i - 1] >> 30)) + static_cast<std::uint32_t>(i);
    mti_ = N;
  }
  // init_by_array with the 32-bit chunks of the seed, least significant first (CPython).
  void seed_int(std::uint64_t seed) {
    std::uint32_t key[2] = {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
    const int len = (seed >> 32) ? 2 : 1;
    init_genrand(19650218u);
    int i = 1, j = 0;
    for (int k = (N > len ? N : len); k; --k) {
      mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1664525u)) + key[j] + static_cast<std::uint32_t>(j);
      ++i; ++j;
      if (i >= N) { mt_[0] = mt_[N - 1]; i = 1; }
      if (j >= len) j = 0;
    }
    for (int k = N - 1; k; --k) {
      mt_[i] = (mt_[i] ^ ((mt_[i - 1] ^ (mt_[i - 1] >> 30)) * 1566083941u)) - static_cast<std::uint32_t>(i);
      ++i;
      if (i >= N) { mt_[0] = mt_[N - 1]; i = 1; }
    }
    mt_[0] = 0x80000000u;
  }
  std::uint32_t next() {
    if (mti_ >= N) {
      for (int k = 0; k < N; ++k) {
        const std::uint32_t y = (mt_[k] & 0x80000000u) | (mt_[(k + 1) % N] & 0x7fffffffu);
        mt_[k] = mt_[(k + M) % N] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
      }
      mti_ = 0;
    }
    std::uint32_t y = mt_[mti_++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    y ^= y >> 18;
    return y;
  }
  std::array<std::uint32_t, N> mt_{};
  int mti_ = N + 1;
};

}  // namespace bedlab::dem
