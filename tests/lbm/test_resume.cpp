// gas:lbm checkpoint/resume: Simulation::save_state -> a new Simulation + restore_checkpoint ->
// N steps repeats the uninterrupted run bitwise (independent number: the uninterrupted run itself).
// Friction is off so that no DEM contact history is needed; contacts, gravity and walls are on.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/errors.h"
#include "engine/simulation.h"
#include "scene/scene.h"

using namespace bedlab;

namespace {

Scene small_lbm_bed() {
  Json j = {
      {"version", 1},
      {"name", "lbm-resume"},
      {"domain", {{"size_m", {0.0036, 0.0072, 0.0027}}}},
      {"walls",
       {{"x_min", "wall"}, {"x_max", "wall"}, {"y_min", "wall"}, {"y_max", "wall"}, {"z_min", "wall"}, {"z_max", "wall"}}},
      {"particles",
       {{"count", 24},
        {"diameter_m", 0.0009},
        {"density_kg_per_m3", 1000},
        {"material", {{"kn_N_per_m", 100}, {"kt_N_per_m", 50}, {"restitution", 0.9}, {"friction", 0.0}}}}},
      {"packing", {{"kind", "random_fill"}, {"seed", 5}, {"fill_height_m", 0.005}, {"initial_speed_m_per_s", 0.02}}},
      {"effects", {{"gravity", true}, {"contacts", true}, {"friction", false}, {"rotation", true}, {"walls", true}}},
      {"gas",
       {{"model", "lbm"},
        {"density_kg_per_m3", 1.14},
        {"viscosity_Pa_s", 1.8e-5},
        {"inlet", {{"kind", "constant"}, {"velocity_m_per_s", 0.3}}},
        {"lbm", {{"cells_per_diameter", 4}, {"collision", "trt"}, {"expected_max_velocity_m_per_s", 0.6}}}}},
      {"run", {{"duration_s", 1.0}, {"dt_fraction_of_collision_time", 0.05}}}};
  return parse_scene(j);
}

}  // namespace

TEST(LbmResume, CheckpointContinuesBitwise) {
  const Scene sc = small_lbm_bed();
  Simulation a(sc);
  // A cut that is not on an LBM step (the coupling phase must be restored too).
  const long long cut = 137, more = 300;
  for (long long s = 0; s < cut; ++s) a.step();
  const double kdem = a.diagnostics().at("lbm_dem_steps_per_lbm_step");
  std::printf("DEM steps per LBM step %g, cut at DEM step %lld\n", kdem, cut);
  const EffectState state = a.save_state();
  ASSERT_TRUE(state.count("gas:lbm/populations"));
  const Particles saved = a.particles();
  const double t_cut = a.time_s();

  Simulation b(sc, saved);
  b.restore_checkpoint(saved, t_cut, cut, state);
  // A checkpoint without the gas state is refused, naming it.
  Simulation r(sc, saved);
  EXPECT_THROW(r.restore_checkpoint(saved, t_cut, cut, EffectState{}), InputError);
  // Control: a restart from the particles alone (fresh lattice) must differ, or the comparison
  // below could not fail.
  Simulation c(sc, saved);
  c.restore(saved, t_cut, cut);
  for (long long s = 0; s < more; ++s) {
    a.step();
    b.step();
    c.step();
  }
  const Particles &pa = a.particles(), &pb = b.particles(), &pc = c.particles();
  ASSERT_EQ(pa.n_local, pb.n_local);
  std::size_t differ = 0, differ_control = 0;
  for (std::size_t i = 0; i < pa.n_local; ++i)
    for (int d = 0; d < 3; ++d) {
      differ += pa.pos[i][d] != pb.pos[i][d] || pa.vel[i][d] != pb.vel[i][d] || pa.force[i][d] != pb.force[i][d];
      differ_control += pa.vel[i][d] != pc.vel[i][d];
    }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(differ_control, 0u);
  EXPECT_EQ(a.diagnostics().at("pressure_drop_Pa"), b.diagnostics().at("pressure_drop_Pa"));
  std::printf("after %lld more steps: pressure_drop %.6f Pa (uninterrupted) %.6f (resumed) %.6f (control)\n", more,
              a.diagnostics().at("pressure_drop_Pa"), b.diagnostics().at("pressure_drop_Pa"),
              c.diagnostics().at("pressure_drop_Pa"));
}
