// HeldForceCoupler (core/model/held_force_coupler.h): the held-force sub-cycling of the gas models.
#include <gtest/gtest.h>

#include "model/held_force_coupler.h"

using namespace bedlab;

namespace {
Particles two_particles() {
  Particles p;
  p.resize(2);
  for (std::size_t i = 0; i < 2; ++i) p.set_sphere(i, 1e-3, 1000);
  return p;
}
}  // namespace

TEST(HeldForceCoupler, FluidStepIsDueEveryKStepsAndWhenTheParticleCountChanges) {
  HeldForceCoupler c;
  c.set_interval(4);
  c.reset(2);
  int due = 0;
  for (long long phase = 0; phase < 12; ++phase) due += c.due(phase, 2);
  EXPECT_EQ(due, 3);                // phases 0, 4, 8
  EXPECT_TRUE(c.due(5, 3));         // a third particle: the held arrays no longer match
  c.set_interval(0);
  EXPECT_EQ(c.interval(), 1);       // at least one DEM step per fluid step
}

TEST(HeldForceCoupler, HeldForceIsAddedOnEveryStepUntilReplaced) {
  // k = 3 DEM steps with the same held force F: the impulse is 3 F dt, as the gas models hold it.
  HeldForceCoupler c(true);
  c.set_interval(3);
  c.reset(2);
  c.force()[0] = {1, 2, 3};
  c.torque()[1] = {0, 0, -1};
  Particles p = two_particles();
  Vec3 sum_f, sum_t;
  for (int step = 0; step < 3; ++step) {
    for (auto& f : p.force) f = {};
    for (auto& t : p.torque) t = {};
    c.apply(p);
    sum_f += p.force[0];
    sum_t += p.torque[1];
  }
  EXPECT_EQ(sum_f.x, 3.0);
  EXPECT_EQ(sum_f.z, 9.0);
  EXPECT_EQ(sum_t.z, -3.0);
  EXPECT_EQ(c.sum_force_y(), 2.0);
}

TEST(HeldForceCoupler, CheckpointRoundTripKeepsEveryValueAndTheLayout) {
  HeldForceCoupler forces(false), both(true);
  forces.reset(2);
  both.reset(2);
  forces.force()[1] = both.force()[1] = {0.1, -0.2, 0.3};
  both.torque()[1] = {4e-9, 5e-9, 6e-9};
  std::vector<double> a, b;
  forces.save(a);
  both.save(b);
  ASSERT_EQ(a.size(), 6u);   // force xyz per particle
  ASSERT_EQ(b.size(), 12u);  // force xyz then torque xyz per particle
  EXPECT_EQ(b[9], 4e-9);
  HeldForceCoupler back(true);
  back.load(b);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.force()[1].y, -0.2);
  EXPECT_EQ(back.torque()[1].z, 6e-9);
}
