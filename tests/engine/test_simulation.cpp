// The engine: effects built per scene, the NaN watchdog, time keeping, saved packings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "engine/effect_list.h"
#include "engine/simulation.h"
#include "engine_test_util.h"
#include "engine/initial_state.h"
#include "metrics/particle_diagnostics.h"
#include "io/hdf5_snapshots.h"

using namespace bedlab;

namespace {

std::vector<std::string> built(const Simulation& s) {
  std::vector<std::string> out;
  for (const auto& p : s.plan())
    if (p.built) out.push_back(p.name);
  return out;
}

TEST(Simulation, BuildsOnlyTheEffectsTheSceneCallsFor) {
  Json j = test::small_scene();
  Simulation full(parse_scene(j));
  EXPECT_EQ(built(full), (std::vector<std::string>{"gravity", "friction", "rotation", "contacts", "walls"}));

  j["particles"]["material"]["friction"] = 0.0;
  j["effects"] = {{"rotation", false}, {"gravity", false}};
  Simulation bare(parse_scene(j));
  EXPECT_EQ(built(bare), (std::vector<std::string>{"contacts", "walls"}));
  for (const auto& p : bare.plan())
    if (!p.built) EXPECT_FALSE(p.why.empty()) << p.name;
  // Without rotation nothing may spin up: omega stays exactly zero.
  for (int s = 0; s < 200; ++s) bare.step();
  for (const auto& w : bare.particles().omega) EXPECT_EQ(norm(w), 0.0);
}

TEST(Simulation, ShippedScenesBuildTheirDeclaredEffects) {
  // Each shipped scene against the effect list its file declares (no gas in the settle scenes).
  for (const char* name : {"demo-settle.json", "paper-table1-settle.json"}) {
    SCOPED_TRACE(name);
    Scene s = load_scene_file(std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/" + name);
    auto plan = plan_effects(s);
    std::vector<std::string> names;
    for (const auto& p : plan)
      if (p.built) names.push_back(p.name);
    EXPECT_EQ(names, (std::vector<std::string>{"gravity", "friction", "rotation", "contacts", "walls"}));
  }
}

TEST(Simulation, TimeIsStepTimesDtAndFreeFallMatchesGravity) {
  // One particle, no contacts reached within 5 ms: y(t) = y0 - g t^2 / 2 (velocity Verlet is exact here).
  Json j = test::small_scene(1);
  j["packing"] = {{"kind", "lattice"}};
  Simulation sim(parse_scene(j));
  sim.particles().pos[0].y = 0.006;  // mid-height: 5 ms of fall (0.12 mm) touches nothing
  double y0 = sim.particles().pos[0].y, v0 = sim.particles().vel[0].y;
  sim.advance_to(0.005);
  double t = sim.time_s();
  EXPECT_DOUBLE_EQ(t, sim.step_count() * sim.dt_s());
  EXPECT_NEAR(sim.particles().pos[0].y, y0 + v0 * t - 0.5 * 9.81 * t * t, 1e-12);
}

TEST(Simulation, WatchdogStopsOnFirstNonFiniteValueNamingIt) {
  Simulation sim(parse_scene(test::small_scene()));
  sim.step();
  sim.particles().vel[7].x = NAN;
  try {
    sim.step();
    FAIL() << "NaN was not caught";
  } catch (const NumericalError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("particle id 7"), std::string::npos) << m;
    EXPECT_NE(m.find("t = "), std::string::npos) << m;
  }
}

TEST(Simulation, FixedBedDoesNotMove) {
  Json j = test::small_scene();
  j["effects"] = {{"dem", false}};
  Simulation sim(parse_scene(j));
  auto before = sim.particles().pos;
  for (int s = 0; s < 100; ++s) sim.step();
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(norm(sim.particles().pos[i] - before[i]), 0.0);
}

TEST(Simulation, SavedPackingSeedsALaterScene) {
  auto dir = test::temp_dir("packing");
  Simulation a(parse_scene(test::small_scene()));
  a.advance_to(0.002);
  {
    SnapshotWriter w((dir / "a.h5").string(), a.scene().source, Json::object());
    w.write(a.particles(), a.time_s(), a.step_count(), a.make_frame());
  }
  Json j = test::small_scene();
  j["packing"] = {{"kind", "hdf5"}, {"file", (dir / "a.h5").string()}};
  Simulation b(parse_scene(j));
  ASSERT_EQ(b.particles().size(), a.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(b.particles().pos[i].y, a.particles().pos[i].y);  // bitwise: stored as float64
    EXPECT_EQ(b.particles().radius[i], a.particles().radius[i]);
  }
  j["particles"]["count"] = 61;
  try {
    Simulation c(parse_scene(j));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "particles.count");
  }
  std::filesystem::remove_all(dir);
}

TEST(Simulation, LiveInletVelocityOverrideIsCheckedAndApplied) {
  Simulation sim(parse_scene(test::small_scene()));
  sim.set_inlet_velocity(0.25);
  EXPECT_DOUBLE_EQ(sim.inlet_velocity_m_per_s(), 0.25);
  EXPECT_THROW(sim.set_inlet_velocity(-1.0), InputError);
  EXPECT_THROW(sim.set_inlet_velocity(NAN), InputError);
  sim.set_inlet_velocity(std::nullopt);
  EXPECT_DOUBLE_EQ(sim.inlet_velocity_m_per_s(), 0.0);
}

}  // namespace

namespace {
// Convection diagnostics of gas runs: centre-third v_y minus the front/rear thirds' mean.
// Particles rising at 0.02 m/s in the centre third and falling at 0.01 m/s at both walls give
// centre 0.02, walls -0.01, index 0.03 m/s (exact: one sample, particle-weighted).
TEST(ParticleDiagnostics, ConvectionIndexSeparatesCentreFromWalls) {
  Json j = test::small_scene();
  j["gas"] = {{"model", "cfd"}};
  Scene s = parse_scene(j);  // box z = 3 mm: thirds [0, 1), [1, 2), [2, 3] mm
  Particles p;
  p.resize(3);
  const double z[3] = {0.5e-3, 1.5e-3, 2.5e-3}, vy[3] = {-0.01, 0.02, -0.01};
  for (int i = 0; i < 3; ++i) {
    p.set_sphere(i, 0.001, 1000);
    p.pos[i] = {0.003, 0.001, z[i]};
    p.vel[i] = {0, vy[i], 0};
    p.id[i] = i;
  }
  auto d = particle_diagnostics(s, p);
  EXPECT_NEAR(d.at("convection_centre_vy_m_per_s"), 0.02, 1e-15);
  EXPECT_NEAR(d.at("convection_walls_vy_m_per_s"), -0.01, 1e-15);
  EXPECT_NEAR(d.at("convection_index_m_per_s"), 0.03, 1e-15);
  j["gas"] = {{"model", "none"}};  // settling scenes do not pay for it
  EXPECT_EQ(particle_diagnostics(parse_scene(j), p).count("convection_index_m_per_s"), 0u);
}
}  // namespace
