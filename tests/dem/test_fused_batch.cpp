// Several DEM steps to one parallel region (Simulation::steps, ContactEffect::fused_steps): the
// same bits as one step at a time, and the refusals of the calls it cannot serve.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "common/errors.h"
#include "dem/contact_effect.h"
#include "dem_scenes.h"
#include "dem_test_util.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::dem;
using test::bed_2400;

namespace {
// 3000 steps of bed_2400 settling from a lattice (gravity, walls, friction, rotation, the
// tangential dashpot) on `threads` threads: one step() at a time, or by Simulation::steps in
// calls of `batch` steps, the particles read between the calls. Returns
// position, velocity and angular velocity of every particle, and the list builds.
std::pair<std::vector<Vec3>, long long> batch_run(int threads, long batch, int jitter) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  ContactEffect::set_rebalance_every(jitter);
  Simulation d(bed_2400("lattice"));
  constexpr long kSteps = 3000;
  double probe = 0;
  for (long k = 0; k < kSteps; k += batch) {
    if (batch == 1) d.step();
    else d.steps(std::min(batch, kSteps - k));
    // A read between the calls: of the const particles (written back, the state stays
    // resident) or of the mutable ones (the next step gathers from them).
    const Simulation& cd = d;
    probe += (k / batch) % 3 == 2 ? d.particles().pos[0].y : cd.particles().pos[0].y;
  }
  long long builds = 0;
  for (const auto& e : d.effects())
    if (auto* c = dynamic_cast<const ContactEffect*>(e.get())) builds = c->neighbors().builds();
  ContactEffect::set_rebalance_every(0);
  omp_set_num_threads(saved);
  EXPECT_EQ(d.step_count(), kSteps);
  std::vector<Vec3> out;
  const Particles& p = d.particles();
  for (const auto* a : {&p.pos, &p.vel, &p.omega}) out.insert(out.end(), a->begin(), a->end());
  return {out, builds};
}
}  // namespace

// Several steps to one parallel region (one step's second half kick joined with the next
// step's first half kick and drift, list rebuilds inside the calls, the balancer moving the
// chunks between regions or the test's jitter) give the same bits as one step at a time.
TEST(FusedBatch, SeveralStepsToARegionGiveTheSameBitsAsOneAtATime) {
  const auto one = batch_run(1, 1, 0);
  EXPECT_GT(one.second, 5) << "too few list builds to test the rebuild inside a call";
  struct Case {
    int threads;
    long batch;
    int jitter;
  };
  for (const Case c : {Case{1, 3000, 0}, Case{2, 1, 0}, Case{2, 3000, 0}, Case{2, 97, 0}, Case{2, 500, 7}}) {
    const auto r = batch_run(c.threads, c.batch, c.jitter);
    EXPECT_EQ(r.second, one.second);
    ASSERT_EQ(r.first.size(), one.first.size());
    for (std::size_t i = 0; i < r.first.size(); ++i) {
      ASSERT_EQ(r.first[i].x, one.first[i].x) << c.threads << " threads, steps of " << c.batch << ", value " << i;
      ASSERT_EQ(r.first[i].y, one.first[i].y) << c.threads << " threads, steps of " << c.batch << ", value " << i;
      ASSERT_EQ(r.first[i].z, one.first[i].z) << c.threads << " threads, steps of " << c.batch << ", value " << i;
    }
  }
}

// The fused step needs a team as large as its chunks: called from inside another parallel region
// (whose nested team has one thread) it is refused with an error that says so, not a hang.
TEST(FusedBatch, StepInsideAParallelRegionIsRefused) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  Simulation d(bed_2400("lattice"));
  std::string what;
#pragma omp parallel num_threads(2)
  {
#pragma omp master
    {
      try {
        d.steps(10);
      } catch (const NumericalError& e) {
        what = e.what();
      }
    }
  }
  omp_set_num_threads(saved);
  EXPECT_NE(what.find("inside a parallel region"), std::string::npos) << what;
}

// advance_to a time more steps away than a step count holds names the argument.
TEST(FusedBatch, TimeTooFarAwayIsRefusedNamingIt) {
  Simulation d(test::dense_scene());
  try {
    d.advance_to(1e300);
    FAIL() << "advance_to(1e300) was not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "t_s");
  }
  EXPECT_EQ(d.step_count(), 0);
}

// Each thread's busy time in the kernels and the passes (ContactEffect::thread_busy_s, the
// bench's `thread_busy_s`) is counted on two threads, and no thread is busy for longer than the
// steps took.
TEST(FusedBatch, ThreadBusyTimesFitInTheWallTime) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  Simulation d(bed_2400("lattice"));
  d.steps(10);  // (the first list and step)
  const ContactEffect* c = nullptr;
  for (const auto& e : d.effects())
    if (auto* ce = dynamic_cast<const ContactEffect*>(e.get())) c = ce;
  ASSERT_NE(c, nullptr);
  const std::vector<double> before = c->thread_busy_s();
  const auto t0 = std::chrono::steady_clock::now();
  d.steps(1000);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<double> after = c->thread_busy_s();
  omp_set_num_threads(saved);
  ASSERT_EQ(after.size(), 4u);
  ASSERT_EQ(before.size(), 4u);
  for (int t = 0; t < 2; ++t) {
    const double kernels = after[2 * t] - before[2 * t], passes = after[2 * t + 1] - before[2 * t + 1];
    EXPECT_GT(kernels, 0) << "thread " << t;
    EXPECT_GT(passes, 0) << "thread " << t;
    EXPECT_LE(kernels + passes, wall) << "thread " << t;
  }
}
