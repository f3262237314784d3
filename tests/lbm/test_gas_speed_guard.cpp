// The gas's stability limits in a column (core/lbm/units.h): the runtime guard on the peak gas speed
// (LbmEffect::check_gas_speed) and the BGK tau limit with a Zou-He inlet and outlet. The lattice step
// is sized for an expected maximum velocity (here 0.6 m/s, fcc_bed.h), but the pores carry gas
// several times the superficial velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/errors.h"
#include "engine/simulation.h"
#include "fcc_bed.h"
#include "scene/scene.h"

using namespace bedlab;

namespace {
struct BedRun {
  double peak = 0;          // lbm_peak_gas_lattice_velocity
  double u_inlet_lat = 0;   // U dt / dx
  double pressure_drop = 0; // Pa
};
// The frozen FCC bed (void fraction 0.427, 10 nodes per FCC cell) at inlet U for `steps` LBM steps.
BedRun run_bed(double U, Json lbm, int steps) {
  test::FccBed bed = test::frozen_fcc_bed(0.427, 10, lbm);
  Particles P = bed.particles;
  World w{bed.scene, P};
  auto eff = test::set_up_gas(w, U);
  for (int s = 0; s < steps; ++s) {
    w.step = s;
    eff->add_forces(w);
  }
  const double dx = 0.9e-3 / bed.cells_per_diameter;
  return {w.diagnostics.at("lbm_peak_gas_lattice_velocity"), U * w.dt_s / dx, w.diagnostics.at("pressure_drop_Pa")};
}
}  // namespace

// U = 0.05 m/s on the defaults (BGK, u_lat 0.1 at 0.6 m/s): the peak is recorded, it is at least the
// mean interstitial speed U / eps (continuity through a layer: 2.34 U) and below the guard's 0.4.
TEST(LbmGasSpeedGuard, PeakSpeedIsRecordedAndExceedsTheMeanInterstitialSpeed) {
  const BedRun r = run_bed(0.05, Json::object(), 640);
  EXPECT_GE(r.peak, r.u_inlet_lat / 0.427);
  EXPECT_LT(r.peak, 0.4);
}

// U = 0.6 m/s with the step that puts U itself at u_lat 0.3 (the largest max_lattice_velocity
// allowed): the pores then run at u_lat >= 0.3 / 0.427 = 0.70, past the Mach guard (0.4). The run
// stops with a NumericalError naming the divergence, the place and gas.lbm.max_lattice_velocity.
TEST(LbmGasSpeedGuard, PoreFlowPastTheMachLimitStopsTheRunNamingTheField) {
  try {
    run_bed(0.6, Json{{"max_lattice_velocity", 0.3}}, 640);
    FAIL() << "pore flow at u_lat >= 0.7 was not stopped";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("diverges"), std::string::npos) << m;
    EXPECT_NE(m.find("gas.lbm.max_lattice_velocity"), std::string::npos) << m;
    EXPECT_NE(m.find("m/s at ("), std::string::npos) << m;
  }
}

// max_lattice_velocity 0.05 (tau - 1/2 = 0.0285): BGK in this column diverged from the inlet after
// 570 steps (Re_g of the peak 20 at step 576, 1e15 at 608), so it is refused at set-up on
// gas.lbm.cells_per_diameter with "trt" as the remedy; TRT at the same step stays bounded over 1500
// steps (peak below the guard, pressure drop finite and positive).
TEST(LbmGasSpeedGuard, BgkColumnBelowItsTauLimitIsRefusedAndTrtStaysBounded) {
  try {
    run_bed(0.05, Json{{"max_lattice_velocity", 0.05}}, 1);
    FAIL() << "BGK at tau - 1/2 = 0.0285 with a Zou-He inlet was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gas.lbm.cells_per_diameter"), std::string::npos) << m;
    EXPECT_NE(m.find("Zou-He"), std::string::npos) << m;
    EXPECT_NE(m.find("\"trt\""), std::string::npos) << m;
  }
  const BedRun r = run_bed(0.05, Json{{"max_lattice_velocity", 0.05}, {"collision", "trt"}}, 1500);
  EXPECT_LT(r.peak, 0.4);
  EXPECT_GE(r.peak, r.u_inlet_lat / 0.427);
  EXPECT_TRUE(std::isfinite(r.pressure_drop));
  EXPECT_GT(r.pressure_drop, 0);
}

// The time-step study's guard (bench/lbm/timestep, docs/validation.md): a moving bed whose lattice
// velocity exceeds 0.04 gets a warning naming gas.lbm.max_lattice_velocity; the step the study
// justifies (0.036 -> lattice velocity 0.032 at the Table 1 DEM step) and a frozen bed do not.
TEST(LbmGasSpeedGuard, MovingBedAboveTheStudiedStepIsWarnedAbout) {
  auto warnings = [](double ulat, bool moving) {
    Json j = {
        {"version", 1},
        {"domain", {{"size_m", {0.0036, 0.0072, 0.0027}}}},
        {"walls",
         {{"x_min", "wall"}, {"x_max", "wall"}, {"y_min", "open"}, {"y_max", "open"}, {"z_min", "wall"}, {"z_max", "wall"}}},
        {"particles",
         {{"count", 24},
          {"diameter_m", 0.0009},
          {"density_kg_per_m3", 1000},
          {"material", {{"kn_N_per_m", 1000}, {"kt_N_per_m", 500}, {"restitution", 0.9}, {"friction", 0.1}}}}},
        {"packing", {{"kind", "random_fill"}, {"seed", 5}, {"fill_height_m", 0.005}}},
        {"effects", {{"dem", moving}}},
        {"gas",
         {{"model", "lbm"},
          {"inlet", {{"kind", "constant"}, {"velocity_m_per_s", 0.3}}},
          {"lbm", {{"cells_per_diameter", 8}, {"collision", "trt"}, {"expected_max_velocity_m_per_s", 0.9},
                   {"max_lattice_velocity", ulat}}}}},
        {"run", {{"duration_s", 0.01}, {"dt_fraction_of_collision_time", 0.05}}}};
    return Simulation(parse_scene(j)).warnings();
  };
  const auto w = warnings(0.05, true);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("gas.lbm.max_lattice_velocity:", 0), 0u) << w[0];
  EXPECT_TRUE(warnings(0.036, true).empty());
  EXPECT_TRUE(warnings(0.05, false).empty()) << "a frozen bed";
}
