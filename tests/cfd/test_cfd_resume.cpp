// Checkpoint/resume of the CFD gas (CfdGasEffect::save_state/load_state): a run that saves its
// state at step N1 (not a multiple of the DEM sub-steps, so the held forces and the
// coupling phase matter) and goes on for N2 steps must equal, bit for bit, a new Simulation
// restored from that state and stepped N2 times. Independent reference: the uninterrupted run
// itself (exact equality, tolerance 0). Friction is off so the DEM has no tangential contact
// history (that part belongs to the DEM checkpoint); the gas is fluidising the bed (U = 0.45).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "dem/contact_effect.h"
#include "engine/simulation.h"
#include "scene/scene.h"

namespace bedlab {
namespace {

Json small_bed() {
  return Json{{"version", 1},
              {"name", "cfd-resume"},
              {"domain", {{"size_m", {0.0144, 0.0288, 0.0054}}}},
              {"walls", {{"y_min", "wall"}, {"y_max", "wall"}}},
              {"particles",
               {{"count", 400},
                {"diameter_m", 0.0009},
                {"density_kg_per_m3", 1000},
                {"size_distribution", {{"kind", "paper"}, {"min_factor", 0.95}, {"max_factor", 1.05}}},
                {"material", {{"kn_N_per_m", 100}, {"kt_N_per_m", 50}, {"restitution", 0.9}, {"friction", 0.1}}}}},
              {"packing", {{"kind", "random_fill"}, {"seed", 5}, {"fill_height_m", 0.012}}},
              {"effects", {{"friction", false}, {"rotation", false}}},
              {"gas",
               {{"model", "cfd"},
                {"drag", "beetstra"},
                {"inlet", {{"kind", "constant"}, {"velocity_m_per_s", 0.45}}},
                {"cfd", {{"dem_substeps", 7}}}}},
              {"run", {{"duration_s", 1.0}, {"dt_fraction_of_collision_time", 0.05}}}};
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// The contacts' resident state (kept in their sorted copies on the steps the gas only adds its
// held forces, written back before each fluid step) gives the very bits of writing the
// particles every step. Reference: the same run with the resident state off.
TEST(CfdResume, ResidentDemStateChangesNoBits) {
  auto run = [](bool resident, bool& was_resident) {
    dem::ContactEffect::set_resident(resident);
    Simulation s(parse_scene(small_bed()));
    const dem::ContactEffect* contacts = nullptr;
    for (const auto& e : s.effects())
      if (auto* c = dynamic_cast<const dem::ContactEffect*>(e.get())) contacts = c;
    was_resident = false;
    for (int n = 0; n < 1003; ++n) {
      s.step();
      was_resident = was_resident || contacts->resident_now();
    }
    dem::ContactEffect::set_resident(true);
    return std::make_pair(s.particles().pos, s.particles().vel);
  };
  bool on = false, off = true;
  const auto a = run(true, on), b = run(false, off);
  EXPECT_TRUE(on);
  EXPECT_FALSE(off);
  EXPECT_TRUE(same_bits(a.first, b.first));
  EXPECT_TRUE(same_bits(a.second, b.second));
}

TEST(CfdResume, RestoredGasContinuesBitwise) {
  const int n1 = 1003, n2 = 1500;  // 1003 = 143 * 7 + 2: saved in the middle of a fluid step
  Simulation a(parse_scene(small_bed()));
  for (int n = 0; n < n1; ++n) a.step();
  const Particles saved = a.particles();
  const double t = a.time_s();
  const long long step = a.step_count();
  const EffectState state = a.save_state();
  ASSERT_TRUE(state.count("gas:cfd/held_forces"));
  for (int n = 0; n < n2; ++n) a.step();

  Simulation b(parse_scene(small_bed()));
  b.restore_checkpoint(saved, t, step, state);
  for (int n = 0; n < n2; ++n) b.step();

  EXPECT_EQ(a.step_count(), b.step_count());
  EXPECT_TRUE(same_bits(a.particles().pos, b.particles().pos));
  EXPECT_TRUE(same_bits(a.particles().vel, b.particles().vel));
  const auto& da = a.diagnostics();
  const auto& db = b.diagnostics();
  for (const char* k : {"pressure_drop_Pa", "fluid_force_per_area_Pa", "mean_void_fraction"})
    EXPECT_EQ(da.at(k), db.at(k)) << k;
  // The run did something: the bed moved under the gas.
  double vmax = 0;
  for (const Vec3& v : a.particles().vel) vmax = std::max(vmax, std::abs(v.y));
  EXPECT_GT(vmax, 1e-3);
}

TEST(CfdResume, CheckpointOfAnotherGridIsRefused) {
  Simulation a(parse_scene(small_bed()));
  a.step();
  EffectState state = a.save_state();
  state["gas:cfd/pressure"].push_back(0.0);
  Simulation b(parse_scene(small_bed()));
  EXPECT_THROW(b.restore_checkpoint(a.particles(), a.time_s(), a.step_count(), state), InputError);
}

// Every saved quantity has its own key: a checkpoint missing one is refused with an error that
// names it, and one saved with another coupling interval is refused by its dem_substeps key.
TEST(CfdResume, MissingOrMismatchedKeyIsNamed) {
  Simulation a(parse_scene(small_bed()));
  a.step();
  const EffectState full = a.save_state();
  for (const char* key : {"gas:cfd/dem_steps_since_setup", "gas:cfd/inlet_superficial_m_per_s", "gas:cfd/drag_sum_N"}) {
    ASSERT_TRUE(full.count(key)) << key;
    EffectState state = full;
    state.erase(key);
    Simulation b(parse_scene(small_bed()));
    try {
      b.restore_checkpoint(a.particles(), a.time_s(), a.step_count(), state);
      ADD_FAILURE() << "a checkpoint without " << key << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  EffectState state = full;
  state["gas:cfd/dem_substeps"] = {8.0};  // the scene gives 7
  Simulation b(parse_scene(small_bed()));
  try {
    b.restore_checkpoint(a.particles(), a.time_s(), a.step_count(), state);
    ADD_FAILURE() << "a checkpoint with 8 DEM sub-steps per fluid step was accepted for a scene with 7";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gas:cfd/dem_substeps"), std::string::npos) << e.what();
  }
}

// Simulation::steps makes the steps between fluid steps several to one parallel region, the
// held forces added before each kick: the same bits as one step() at a time (tolerance 0), on
// one thread (400 particles) and on two (2400, with friction), in calls that start and end
// anywhere in the coupling cycle (7 DEM steps per fluid step), the particles read between them.
TEST(CfdResume, SeveralStepsToARegionGiveTheSameBitsAsOneAtATime) {
  Json big = small_bed();
  big["domain"]["size_m"] = {0.0288, 0.0576, 0.0054};
  big["particles"]["count"] = 2400;
  big["packing"]["fill_height_m"] = 0.03;
  big["effects"] = {{"friction", true}, {"rotation", true}};
  const int saved = omp_get_max_threads();
  for (const auto& [scene, threads] : {std::make_pair(small_bed(), 1), std::make_pair(big, 2)}) {
    omp_set_num_threads(threads);
    auto run = [&](long batch) {
      Simulation s(parse_scene(scene));
      const Simulation& cs = s;
      constexpr long kSteps = 1003;
      double probe = 0;
      for (long k = 0; k < kSteps; k += batch) {
        if (batch == 1) s.step();
        else s.steps(std::min(batch, kSteps - k));
        probe += cs.particles().pos[0].y;
      }
      EXPECT_EQ(s.step_count(), kSteps);
      return std::make_pair(s.particles().pos, s.particles().vel);
    };
    const auto one = run(1);
    for (const long batch : {1003L, 100L, 13L}) {
      const auto r = run(batch);
      EXPECT_TRUE(same_bits(r.first, one.first)) << threads << " threads, steps of " << batch;
      EXPECT_TRUE(same_bits(r.second, one.second)) << threads << " threads, steps of " << batch;
    }
  }
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace bedlab
