// D3Q19 velocity set (Qian, d'Humieres & Lallemand 1992). Opposite pairs are (1,2), (3,4), ...
// so opp(i) = i + 1 for odd i, i - 1 for even i > 0. Weights: 1/3 (rest), 1/18 (axes), 1/36 (edges).
#pragma once

namespace bedlab::lbm {

constexpr int Q = 19;
constexpr int EX[Q] = {0, 1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0};
constexpr int EY[Q] = {0, 0, 0, 1, -1, 0, 0, 1, -1, -1, 1, 0, 0, 0, 0, 1, -1, 1, -1};
constexpr int EZ[Q] = {0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 1, -1, -1, 1, 1, -1, -1, 1};
constexpr double W[Q] = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                         1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                         1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
constexpr int opp(int i) { return i == 0 ? 0 : (i % 2 == 1 ? i + 1 : i - 1); }
constexpr int component(int i, int axis) { return axis == 0 ? EX[i] : (axis == 1 ? EY[i] : EZ[i]); }

// Index of the direction (ex, ey, ez); -1 if it is not in the set.
constexpr int direction_index(int ex, int ey, int ez) {
  for (int i = 0; i < Q; ++i)
    if (EX[i] == ex && EY[i] == ey && EZ[i] == ez) return i;
  return -1;
}

}  // namespace bedlab::lbm
