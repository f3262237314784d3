// Hard LBM-DEM cases (gas.model = "lbm") through the public Simulation: the stability limits of
// core/lbm/units.cpp (tau - 1/2, lattice velocity, grid Reynolds number) must refuse a scene with
// the gas.lbm field to change, and what they accept must stay bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "stability_util.h"

namespace bedlab::stability {
namespace {

// 1 mm particles, y_min Zou-He velocity inlet, y_max pressure outlet, walls elsewhere.
Json lbm_json(const Vec3& box, int n, double U, const Json& lbm, double mu_gas = 1.8e-5) {
  Json j = dem_scene(box, n, 0.9, 0.1);
  j["walls"] = {{"y_min", "open"}, {"y_max", "open"}};
  j["gas"] = {{"model", "lbm"}, {"viscosity_Pa_s", mu_gas}, {"inlet", {{"velocity_m_per_s", U}}}, {"lbm", lbm}};
  return j;
}

float max_gas_speed(const Simulation& sim) {
  Frame f = sim.make_frame();
  if (!f.slice) return -1;
  const auto& v = f.slice->values.at("gas_speed_m_per_s");
  float m = 0;
  for (float x : v) {
    if (!std::isfinite(x)) return std::numeric_limits<float>::infinity();
    m = std::max(m, x);
  }
  return m;
}

// tau - 1/2 = 0.001 exactly: N = 4 (dx = 0.25 mm), one DEM step per LBM step of dt = 1 us, and the
// viscosity that gives nu_lat = nu dt / dx^2 = 0.001 / 3. Below both limits of this column (BGK with
// its Zou-He inlet and outlet 0.05, TRT 0.002): refused with InputError on gas.lbm.cells_per_diameter, the message giving the value,
// the limit of that collision and the N that would reach it.
void check_tau(const char* collision, const char* limit) {
  const double dx = kD / 4, dt = 1e-6, rho_g = 1.14;
  const double mu = rho_g * (0.001 / 3) * dx * dx / dt;
  Json j = lbm_json({0.004, 0.008, 0.004}, 1, 0.1, {{"cells_per_diameter", 4}, {"coupling_interval", 1}, {"collision", collision}}, mu);
  j["run"]["dt_s"] = dt;
  Scene s = parse_scene(j);
  InputError e = expect_input_error([&] { Simulation sim(s, place({{0.002, 0.004, 0.002}})); });
  const std::string m = e.what();
  EXPECT_EQ(e.field(), "gas.lbm.cells_per_diameter") << m;
  EXPECT_NE(m.find("tau - 1/2 = 0.001"), std::string::npos) << m;
  EXPECT_NE(m.find(std::string("below the stable limit ") + limit), std::string::npos) << m;
  EXPECT_NE(m.find(std::string("\"") + collision + "\""), std::string::npos) << m;
  EXPECT_NE(m.find("cells_per_diameter >="), std::string::npos) << m;
}
TEST(StabilityLbm, TauExcess0p001BgkIsRefused) { check_tau("bgk", "0.05"); }
TEST(StabilityLbm, TauExcess0p001TrtIsRefused) { check_tau("trt", "0.002"); }

// Just above the TRT limit (tau - 1/2 = 0.0025, same set-up): accepted, and 300 LBM steps of
// the impulsively started inlet with one fixed particle stay bounded (gas speed <= 3 U).
TEST(StabilityLbm, TauExcessJustAboveTrtLimitStaysBounded) {
  const double dx = kD / 4, dt = 1e-6, rho_g = 1.14, U = 0.1;
  const double mu = rho_g * (0.0025 / 3) * dx * dx / dt;
  Json j = lbm_json({0.004, 0.008, 0.004}, 1, U, {{"cells_per_diameter", 4}, {"coupling_interval", 1}, {"collision", "trt"}}, mu);
  j["run"]["dt_s"] = dt;
  j["effects"] = {{"dem", false}};
  Simulation sim(parse_scene(j), place({{0.002, 0.004, 0.002}}));
  for (int k = 0; k < 300; ++k) sim.step();
  EXPECT_NEAR(sim.diagnostics().at("lbm_tau") - 0.5, 0.0025, 1e-9);
  const float vmax = max_gas_speed(sim);
  EXPECT_GT(vmax, 0.5 * U);
  EXPECT_LE(vmax, 3 * U);
  EXPECT_TRUE(finite_diagnostics(sim));
}

// U = 1 m/s with the defaults (BGK, N = 6, u_lat <= 0.1 at 3 U): tau - 1/2 = 0.0058 < 0.01,
// refused on gas.lbm.cells_per_diameter with the remedy (N or "trt") in the message.
TEST(StabilityLbm, InletOneMeterPerSecondBgkDefaultsAreRefused) {
  Scene s = parse_scene(lbm_json({0.006, 0.012, 0.006}, 1, 1.0, Json::object()));
  InputError e = expect_input_error([&] { Simulation sim(s, place({{0.003, 0.006, 0.003}})); });
  EXPECT_EQ(e.field(), "gas.lbm.cells_per_diameter") << e.what();
  EXPECT_NE(std::string(e.what()).find("collision \"trt\""), std::string::npos) << e.what();
}

// U = 1 m/s with TRT and N = 8 (u_lat = 0.061, grid Reynolds 23.7 just under the TRT limit 25):
// accepted; 150 LBM steps with 8 free particles stay bounded: gas speed <= 3 U (the expected
// maximum the lattice was sized for), particle speed <= gas speed + g t, all finite.
TEST(StabilityLbm, InletOneMeterPerSecondTrtNearGridReynoldsLimitStaysBounded) {
  const Vec3 box{0.004, 0.008, 0.004};
  std::vector<Vec3> pos;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) pos.push_back({0.0013 + 0.0014 * i, 0.003 + 0.0014 * j, 0.0013 + 0.0014 * k});
  Json j = lbm_json(box, 8, 1.0, {{"cells_per_diameter", 8}, {"collision", "trt"}});
  Simulation sim(parse_scene(j), place(pos));
  for (int k = 0; k < 150; ++k) sim.step();
  EXPECT_LE(sim.diagnostics().at("lbm_mach") / std::sqrt(3.0), 0.1 + 1e-9);  // u_lat at 3 U
  const float vmax = max_gas_speed(sim);
  EXPECT_GT(vmax, 0.5);
  EXPECT_LE(vmax, 3.0);
  const Particles& p = sim.particles();
  ASSERT_TRUE(finite_state(p));
  for (std::size_t i = 0; i < p.n_local; ++i) EXPECT_LE(norm(p.vel[i]), vmax + kG * sim.time_s());
  EXPECT_TRUE(finite_diagnostics(sim));
}

// Lattice velocity at and above its limit: max_lattice_velocity = 0.31 is refused by the parser,
// and a coupling interval that would push u_lat above max_lattice_velocity is refused on
// gas.lbm.coupling_interval with the largest allowed interval.
TEST(StabilityLbm, LatticeVelocityAboveLimitIsRefused) {
  {
    Json j = lbm_json({0.006, 0.012, 0.006}, 1, 1.0, {{"max_lattice_velocity", 0.31}});
    Scene s = parse_scene(j);
    InputError e = expect_input_error([&] { Simulation sim(s, place({{0.003, 0.006, 0.003}})); });
    EXPECT_EQ(e.field(), "gas.lbm.max_lattice_velocity") << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 0.3]"), std::string::npos) << e.what();
  }
  {
    Json j = lbm_json({0.006, 0.012, 0.006}, 1, 1.0,
                      {{"max_lattice_velocity", 0.3}, {"collision", "trt"}, {"coupling_interval", 1000}});
    Scene s = parse_scene(j);
    InputError e = expect_input_error([&] { Simulation sim(s, place({{0.003, 0.006, 0.003}})); });
    EXPECT_TRUE(e.field() == "gas.lbm.coupling_interval" || e.field() == "run.dt_s") << e.what();
    EXPECT_NE(std::string(e.what()).find("lattice velocity"), std::string::npos) << e.what();
  }
}

// The inlet faster than gas.lbm.expected_max_velocity_m_per_s, the speed the lattice step was
// sized for: U = 1 m/s against expected 0.3 m/s at max_lattice_velocity 0.3 puts the inlet's
// lattice velocity at 1.0 (Ma = 1.7; tau - 1/2 ~ 0.1, Re_g ~ 9 at the design u_lat, so the
// scene passes every check of units.cpp). Expected: refused on
// gas.lbm.expected_max_velocity_m_per_s (it must be >= the schedule's largest U), or bounded.
// Was: accepted, then NumericalError at t = 0.003487 s; fixed: LbmEffect refuses the schedule.
Json above_expected_json(double U_scene) {
  Json j = lbm_json({0.004, 0.008, 0.004}, 1, U_scene,
                    {{"cells_per_diameter", 4}, {"collision", "trt"}, {"max_lattice_velocity", 0.3},
                     {"expected_max_velocity_m_per_s", 0.3}});
  j["effects"] = {{"dem", false}};
  j["gas"]["viscosity_Pa_s"] = 9.5e-6;
  return j;
}
void run_refused_or_bounded(Simulation& sim) {
  for (int k = 0; k < 10000; ++k) sim.step();  // ~100 LBM steps
  const float vmax = max_gas_speed(sim);
  EXPECT_TRUE(std::isfinite(vmax));
  EXPECT_LE(vmax, 3.0) << "accepted, but the gas is not bounded";
}
TEST(StabilityLbm, InletAboveExpectedMaxVelocityIsRefusedOrBounded) {
  Scene s = parse_scene(above_expected_json(1.0));
  try {
    Simulation sim(s, place({{0.002, 0.004, 0.002}}));
    run_refused_or_bounded(sim);
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find("expected_max_velocity_m_per_s"), std::string::npos) << e.what();
  } catch (const NumericalError& e) {
    ADD_FAILURE() << "accepted, then blew up: " << e.what();
  }
}
// The same through the live override (GUI slider, Simulation::set_inlet_velocity accepts
// [0, 20] m/s whatever the gas model): a scene at U = 0.1 m/s (expected max 0.3) driven at 1 m/s.
// Expected: set_inlet_velocity refuses (InputError naming the limit) or the run stays bounded.
// Was: accepted, then NumericalError; fixed: set_inlet_velocity checks each effect's
// max_inlet_velocity_m_per_s (the LBM's expected_max_velocity).
TEST(StabilityLbm, LiveInletOverrideAboveLatticeLimitIsRefusedOrBounded) {
  Scene s = parse_scene(above_expected_json(0.1));
  Simulation sim(s, place({{0.002, 0.004, 0.002}}));
  try {
    sim.set_inlet_velocity(1.0);
    run_refused_or_bounded(sim);
  } catch (const InputError& e) {
    SUCCEED() << e.what();
  } catch (const NumericalError& e) {
    ADD_FAILURE() << "accepted, then blew up: " << e.what();
  }
}

// A particle reaching the pressure outlet: launched upwards at 1 m/s in a gas at U = 0.1 m/s, it
// crosses y_max (partly outside the lattice for a while) and leaves. Expectation: no crash or
// out-of-range access; once outside, no fluid force on it; the gas stays finite.
TEST(StabilityLbm, ParticleLeavesThroughOutlet) {
  const Vec3 box{0.004, 0.008, 0.004};
  Json j = lbm_json(box, 1, 0.1, {{"cells_per_diameter", 4}, {"collision", "trt"}});
  Simulation sim(parse_scene(j), place({{0.002, 0.007, 0.002}}));
  Particles& p = sim.particles();
  p.vel[0] = {0, 1.0, 0};
  sim.restore(p, 0, 0);
  while (sim.particles().pos[0].y < box.y + kD) sim.step();
  for (int k = 0; k < 200; ++k) sim.step();
  const Particles& q = sim.particles();
  ASSERT_TRUE(finite_state(q));
  EXPECT_GT(q.pos[0].y, box.y + kD);
  const double g_only = q.mass[0] * kG;
  EXPECT_NEAR(norm(q.force[0]), g_only, 1e-9 * g_only);  // gravity only: the lattice lets it go
  EXPECT_TRUE(std::isfinite(max_gas_speed(sim)));
  EXPECT_EQ(sim.diagnostics().at("lbm_solid_nodes"), 0.0);
}

}  // namespace
}  // namespace bedlab::stability
