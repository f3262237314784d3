// The bubble metric (metrics/bubble_metric.h) on synthetic arrangements with known answers:
// a simple-cubic packed bed of spacing d (eps = 1 - pi/6 = 0.476 everywhere, below the 0.8
// threshold) with holes cut out of it.
//  - no hole: no bubble;
//  - a hole 2 d wide, 2 layers high, through the full thickness, with 4 layers above: a bubble;
//    its covered area (void windows, d/2 columns) lies between the hole's inner 1 d x 1 d and
//    its outer 3 d x 3 d (particles removed are centred in the 2 d x 2 d hole);
//  - the same hole through the front half of the thickness only: the full-thickness window
//    averages (1 + 0.476) / 2 = 0.74 < 0.8: no bubble;
//  - the hole in the top layers (open to the freeboard, no roof): no bubble;
//  - the full-thickness hole only one particle column wide (1 d): a bubble (one window exactly
//    between the neighbours' surfaces is empty).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "metrics/bubble_metric.h"

namespace bedlab {
namespace {

constexpr double kD = 0.9e-3;
const Vec3 kBox{32 * kD, 40 * kD, 6 * kD};
constexpr int kLayers = 12;

// Simple cubic lattice, centres at (i + 1/2) d; remove(i, j, k) cuts a site out.
Particles lattice(const std::function<bool(int, int, int)>& remove) {
  Particles p;
  std::size_t n = 0;
  p.resize(32 * kLayers * 6);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < kLayers; ++j)
      for (int i = 0; i < 32; ++i) {
        if (remove(i, j, k)) continue;
        p.pos[n] = Vec3{(i + 0.5) * kD, (j + 0.5) * kD, (k + 0.5) * kD};
        p.set_sphere(n, kD, 1000);
        p.id[n] = static_cast<std::int64_t>(n);
        ++n;
      }
  p.resize(n);
  return p;
}

BubbleMetric metric(const Particles& p) { return bubble_metric(p, kBox, kD, kLayers * kD); }

TEST(BubbleMetric, PackedBedHasNone) {
  BubbleMetric m = metric(lattice([](int, int, int) { return false; }));
  EXPECT_FALSE(m.present);
  EXPECT_EQ(m.void_windows, 0);
  EXPECT_EQ(m.area_fraction, 0.0);
}

TEST(BubbleMetric, FullThicknessHoleUnderTheBedIsABubble) {
  BubbleMetric m = metric(lattice([](int i, int j, int) { return i >= 15 && i <= 16 && j >= 6 && j <= 7; }));
  EXPECT_TRUE(m.present);
  const double bed_area = kBox.x * kLayers * kD;
  EXPECT_GE(m.area_fraction, 1 * kD * kD / bed_area);
  EXPECT_LE(m.area_fraction, 9 * kD * kD / bed_area);
}

TEST(BubbleMetric, HalfThicknessHoleIsNot) {
  BubbleMetric m = metric(lattice([](int i, int j, int k) { return i >= 15 && i <= 16 && j >= 6 && j <= 7 && k < 3; }));
  EXPECT_FALSE(m.present);
}

TEST(BubbleMetric, HoleOpenToTheFreeboardIsNot) {
  BubbleMetric m = metric(lattice([](int i, int j, int) { return i >= 15 && i <= 16 && j >= kLayers - 2; }));
  EXPECT_FALSE(m.present);
}

TEST(BubbleMetric, OneDiameterWideHoleIsABubble) {
  BubbleMetric m = metric(lattice([](int i, int j, int) { return i == 10 && j >= 3 && j <= 5; }));
  EXPECT_TRUE(m.present);
}

}  // namespace
}  // namespace bedlab
