// The inlet velocity schedule U(t) against hand-computed values.
#include <gtest/gtest.h>

#include "scene/inlet_schedule.h"

TEST(InletSchedule, SweepGoesUpAndDownInEqualSteps) {
  bedlab::InletSchedule s;
  s.kind = "sweep";
  s.sweep_max_m_per_s = 0.45;
  s.sweep_step_m_per_s = 0.03;
  s.sweep_hold_s = 0.2;
  // Levels 0, 0.03, ..., 0.45 (16) then 0.42 ... 0 (15): 31 plateaus (the seed's Figure 1 sweep).
  EXPECT_NEAR(s.end_time_s(), 31 * 0.2, 1e-12);
  EXPECT_NEAR(s.at(0.1), 0.0, 1e-12);
  EXPECT_NEAR(s.at(0.3), 0.03, 1e-12);
  EXPECT_NEAR(s.at(15 * 0.2 + 0.1), 0.45, 1e-12);
  EXPECT_NEAR(s.at(16 * 0.2 + 0.1), 0.42, 1e-12);
  EXPECT_NEAR(s.at(30 * 0.2 + 0.1), 0.0, 1e-12);
  EXPECT_NEAR(s.at(100), 0.0, 1e-12);
  auto p = s.plateaus(1e9);
  ASSERT_EQ(p.size(), 31u);
  EXPECT_NEAR(p[15].velocity_m_per_s, 0.45, 1e-12);
}

TEST(InletSchedule, StepsHoldEachValueFromItsTime) {
  bedlab::InletSchedule s;
  s.kind = "steps";
  s.times_s = {0, 0.5, 1.0};
  s.velocities_m_per_s = {0.1, 0.2, 0.05};
  EXPECT_DOUBLE_EQ(s.at(0.0), 0.1);
  EXPECT_DOUBLE_EQ(s.at(0.49), 0.1);
  EXPECT_DOUBLE_EQ(s.at(0.5), 0.2);
  EXPECT_DOUBLE_EQ(s.at(3.0), 0.05);
  auto p = s.plateaus(2.0);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[2].end_s, 2.0);
}
