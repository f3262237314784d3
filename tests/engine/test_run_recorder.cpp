// Summary figures: time averages, the dP(U) table of a sweep and U_mf, on synthetic series
// whose answers are known by construction.
#include <gtest/gtest.h>
#include <numbers>

#include "engine/run_recorder.h"
#include "engine_test_util.h"

using namespace bedlab;

TEST(RunRecorder, UmfIsWhereTheBranchReachesThePlateau) {
  // Linear rise dp = 1000 U up to the plateau 200 Pa: 0.95 * 200 is reached at U = 0.19.
  std::vector<double> u{0, 0.1, 0.2, 0.3}, dp{0, 100, 200, 200};
  EXPECT_NEAR(minimum_fluidisation_velocity(u, dp, 200), 0.19, 1e-12);
  EXPECT_TRUE(std::isnan(minimum_fluidisation_velocity({0, 0.1}, {0, 10}, 200)));
}

TEST(RunRecorder, SweepTableAndHysteresis) {
  Json j = test::small_scene();
  j["walls"] = {{"y_min", "open"}};
  j["gas"] = {{"model", "cfd"}, {"inlet", {{"kind", "sweep"}, {"max_velocity_m_per_s", 0.3}, {"step_m_per_s", 0.1},
                                           {"hold_s", 1.0}}}};
  j["run"]["duration_s"] = 7.0;
  Scene s = parse_scene(j);
  RunRecorder rec(s);
  double w = rec.weight_per_area_Pa();
  // Rising: packed bed dp = k U with the plateau reached at 0.25; falling: reached at 0.15.
  auto dp_of = [&](double u, bool falling) { return std::min(w, w * u / (falling ? 0.15 : 0.25)); };
  for (int k = 0; k < 700; ++k) {
    double t = k * 0.01;
    double u = s.gas.inlet.at(t);
    rec.add({t, u, {{"pressure_drop_Pa", dp_of(u, t >= 4.0)}}});
  }
  Json f = rec.summary();
  ASSERT_EQ(f["pressure_drop_table"].size(), 7u);
  // Levels are 0.1 apart; U_mf interpolates linearly between the two levels around 0.95 w:
  // rising 0.2 (0.8 w) -> 0.3 (w): 0.275; falling 0.1 (w/1.5) -> 0.2 (w): 0.1 + 0.1 (0.95 - 2/3) / (1/3) = 0.185.
  EXPECT_NEAR(f["umf_rising_m_per_s"].get<double>(), 0.275, 1e-9);
  EXPECT_NEAR(f["umf_falling_m_per_s"].get<double>(), 0.185, 1e-9);
}

TEST(RunRecorder, WeightPerAreaIsBuoyantWeightOverCrossSection) {
  // Table 1: 6144 spheres of 0.9 mm, 1000 vs 1.14 kg/m3, 28.8 x 5.4 mm: about 147 Pa (issue text).
  Json j = test::small_scene();
  j["domain"]["size_m"] = {0.0288, 0.0576, 0.0054};
  j["particles"]["count"] = 6144;
  j["particles"]["diameter_m"] = 0.0009;
  j["walls"] = {{"y_min", "open"}};
  j["gas"] = {{"model", "cfd"}};
  Scene s = parse_scene(j);
  RunRecorder rec(s);
  double v = 6144 * std::numbers::pi * std::pow(0.9e-3, 3) / 6;
  EXPECT_NEAR(rec.weight_per_area_Pa(), v * (1000 - 1.14) * 9.81 / (0.0288 * 0.0054), 1e-9);
  EXPECT_NEAR(rec.weight_per_area_Pa(), 147.0, 1.5);
}
