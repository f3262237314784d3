// Resume from a checkpoint equals the uninterrupted run bitwise (fixed thread count): run A
// goes to T; run B goes to T/2, writes a checkpoint file (particles incl. F(t), effect state),
// a new Simulation is built from that file and continues to T. Positions, velocities, angular
// velocities and forces must carry the same bits as A's. Friction is on, so the tangential
// spring history (pairs and walls) decides the result; a control resumed WITHOUT the effect
// state must differ, which shows the comparison can fail.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <cstring>

#include "common/errors.h"
#include "engine/simulation.h"
#include "engine_test_util.h"
#include "io/checkpoint.h"

using namespace bedlab;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Number of particles whose pos, vel, omega or force differ in any bit.
int differing(const Particles& a, const Particles& b) {
  EXPECT_EQ(a.n_local, b.n_local);
  int bad = 0;
  for (std::size_t i = 0; i < std::min(a.n_local, b.n_local); ++i) {
    bool same = a.id[i] == b.id[i];
    for (int c = 0; c < 3; ++c)
      same = same && same_bits(a.pos[i][c], b.pos[i][c]) && same_bits(a.vel[i][c], b.vel[i][c]) &&
             same_bits(a.omega[i][c], b.omega[i][c]) && same_bits(a.force[i][c], b.force[i][c]);
    bad += !same;
  }
  return bad;
}

// 100 frictional 1 mm spheres thrown at 0.2 m/s into a 6 x 12 x 3 mm box under 10 g: they pile
// up on the floor within ~15 ms, so pair and wall contacts start, slide, stick and end.
Json friction_scene(double duration) {
  Json j = test::small_scene(100, duration);
  j["packing"] = {{"kind", "random_fill"}, {"seed", 7}, {"initial_speed_m_per_s", 0.2}};
  j["gravity_m_per_s2"] = {0, -100, 0};
  j["particles"]["material"]["friction"] = 0.5;
  j["run"]["threads"] = 1;
  return j;
}

// 60 spheres in a small CFD-DEM bed: 6 x 12 x 6 mm, gas inlet at the bottom (a distributor wall
// for the particles), U = 0.3 m/s.
Json cfd_scene(double duration) {
  Json j = test::small_scene(60, duration);
  j["domain"]["size_m"] = {0.006, 0.012, 0.006};
  j["packing"] = {{"kind", "random_fill"}, {"seed", 5}, {"fill_height_m", 0.006}};
  j["particles"]["material"]["friction"] = 0.3;
  j["walls"] = {{"y_max", "open"}};
  j["gas"] = {{"model", "cfd"}, {"density_kg_per_m3", 1.2}, {"viscosity_Pa_s", 1.8e-5},
              {"inlet", {{"velocity_m_per_s", 0.3}}}};
  j["run"]["threads"] = 1;
  return j;
}

struct Resumed {
  Particles particles;
  EffectState saved;
};

// B: to t_half, checkpoint file, a new Simulation from the file, on to t_end.
Resumed run_resumed(const Json& j, double t_half, double t_end, bool with_effect_state) {
  const Scene scene = parse_scene(j);
  auto dir = test::temp_dir("resume_ckpt");
  const std::string path = (dir / "checkpoint.h5").string();
  Resumed r;
  {
    Simulation b(scene);
    b.advance_to(t_half);
    r.saved = b.save_state();
    write_checkpoint(path, b.particles(), b.time_s(), b.step_count(), scene.source, r.saved);
  }
  const Checkpoint ck = read_checkpoint(path);
  Simulation c(parse_scene(ck.scene), ck.particles);
  c.restore_checkpoint(ck.particles, ck.time_s, ck.step, with_effect_state ? ck.extra_state : ExtraState{});
  c.advance_to(t_end);
  r.particles = c.particles();
  std::filesystem::remove_all(dir);
  return r;
}

std::size_t records(const EffectState& s, const std::string& key, std::size_t width) {
  auto it = s.find(key);
  return it == s.end() ? 0 : it->second.size() / width;
}

}  // namespace

TEST(Resume, DemWithFrictionIsBitwiseEqualToTheUninterruptedRun) {
  omp_set_num_threads(1);
  const double T = 0.02;  // 8000 steps of dt = t_c / 20 = 2.5 us
  const Json j = friction_scene(T);
  Simulation a(parse_scene(j));
  a.advance_to(T);
  ASSERT_GT(a.step_count(), 1000);

  const Resumed b = run_resumed(j, T / 2, T, true);
  // The checkpoint held real history: sliding pairs and wall contacts.
  std::printf("checkpoint at t = %g s: %zu pair and %zu wall contacts with tangential history\n", T / 2,
              records(b.saved, "contacts/history", 5), records(b.saved, "walls/history", 4));
  EXPECT_GT(records(b.saved, "contacts/history", 5), 20u);
  EXPECT_GT(records(b.saved, "walls/history", 4), 10u);
  EXPECT_EQ(records(b.saved, "contacts/build_positions", 3), 100u);
  EXPECT_EQ(differing(a.particles(), b.particles), 0) << "of 100 particles differ after resume";

  // Control: the same resume without the effect state (no history, list from the checkpoint
  // positions) does not reproduce A.
  const Resumed c = run_resumed(j, T / 2, T, false);
  EXPECT_GT(differing(a.particles(), c.particles), 10);
}

// A checkpoint whose contact arrays have the wrong size is refused naming the key (the
// neighbour list's build positions, the rebuild test's shift); nothing is half restored.
TEST(Resume, MalformedContactStateIsRefusedNamingTheKey) {
  omp_set_num_threads(1);
  Simulation a(parse_scene(friction_scene(0.002)));
  a.advance_to(0.001);
  const EffectState full = a.save_state();
  for (const char* key : {"contacts/build_positions", "contacts/rebuild_shift"}) {
    ASSERT_TRUE(full.count(key)) << key;
    EffectState state = full;
    state[key].pop_back();
    Simulation b(parse_scene(friction_scene(0.002)));
    try {
      b.restore_checkpoint(a.particles(), a.time_s(), a.step_count(), state);
      ADD_FAILURE() << "a checkpoint with a short " << key << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

// The threaded kernels (>= 2048 particles: per-thread force buffers, pair-balanced row chunks,
// fixed-order reduction) with 2 OpenMP threads: resume with the same thread count is bitwise.
TEST(Resume, TwoThreadsAreBitwiseEqualToTheUninterruptedRun) {
  omp_set_num_threads(2);
  const double T = 0.001;  // 400 steps
  Json j = friction_scene(T);
  j["domain"]["size_m"] = {0.03, 0.03, 0.006};
  j["particles"]["count"] = 2100;
  j["packing"]["initial_speed_m_per_s"] = 0.5;
  j["run"]["threads"] = 2;
  Simulation a(parse_scene(j));
  a.advance_to(T);
  const Resumed b = run_resumed(j, T / 2, T, true);
  omp_set_num_threads(1);
  std::printf("2 threads, 2100 particles: %zu pair and %zu wall contacts with history at T/2\n",
              records(b.saved, "contacts/history", 5), records(b.saved, "walls/history", 4));
  EXPECT_GT(records(b.saved, "contacts/history", 5), 10u);
  EXPECT_EQ(differing(a.particles(), b.particles), 0) << "of 2100 particles differ after resume";
}

// Writing a checkpoint must not perturb the run that goes on (save_state has no side effect on
// the trajectory): A with a save_state at T/2 equals A without one.
TEST(Resume, SavingStateDoesNotPerturbTheRun) {
  omp_set_num_threads(1);
  const double T = 0.01;
  const Json j = friction_scene(T);
  Simulation a(parse_scene(j)), b(parse_scene(j));
  a.advance_to(T);
  b.advance_to(T / 2);
  (void)b.save_state();
  b.advance_to(T);
  EXPECT_EQ(differing(a.particles(), b.particles()), 0);
}

TEST(Resume, CfdDemIsBitwiseEqualToTheUninterruptedRun) {
  omp_set_num_threads(1);
  const double T = 0.006;
  const Json j = cfd_scene(T);
  Simulation a(parse_scene(j));
  a.advance_to(T);
  const Resumed b = run_resumed(j, T / 2, T, true);
  EXPECT_GT(records(b.saved, "gas:cfd/pressure", 1), 0u) << "gas:cfd saved no state";
  EXPECT_EQ(differing(a.particles(), b.particles), 0) << "of 60 particles differ after resume";
}
