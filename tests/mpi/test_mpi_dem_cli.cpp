// bedlab-cli with the DEM in slabs under mpiexec, through the real binaries: a small Table 1 bed
// settled on 2 ranks against one process (bed statistics), resume on 2 ranks (bitwise), and the
// refusals before any work (slabs thinner than the cut-off, slabs with a gas model, a bad mode).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mpi_cli_util.h"
#include "io/hdf5_snapshots.h"
#include "scene/scene.h"

using namespace bedlab;
namespace fs = std::filesystem;

namespace {

const std::string kSettle = std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/paper-table1-settle.json";
using test::cli;
using test::mpi_cli;
using test::slurp;
using test::temp_dir;

Json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return Json::parse(in);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

// 1024 of the Table 1 spheres poured into the Table 1 box and settled for 0.3 s (the kinetic
// energy is then ~1e-10 J): the bed on 2 ranks (slabs along x) against one process.
TEST(MpiDemCli, SettledBedOnTwoRanksAsOnOne) {
  const fs::path dir = temp_dir("mpi-dem-settle");
  const std::string args = kSettle + " --set particles.count=1024 --set run.duration_s=0.3 --set output.snapshot_every_s=0.3 --quiet";
  auto r1 = cli("run " + args + " --out " + (dir / "one").string());
  ASSERT_EQ(r1.status, 0) << r1.output;
  auto r2 = mpi_cli(2, "run " + args + " --out " + (dir / "two").string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  const Json a = summary(dir / "one"), b = summary(dir / "two");
  EXPECT_EQ(b["status"], "ok");
  EXPECT_EQ(b["dem_decomposition"], "slab");  // (a DEM-only scene under mpirun)
  const double h1 = a["final_bed_height_m"], h2 = b["final_bed_height_m"];
  const double v1 = a["final_bed_void_fraction"], v2 = b["final_bed_void_fraction"];
  std::printf("settled bed: height %.9g m on one process, %.9g m on 2 ranks (relative %.3g); void fraction %.6g / %.6g\n", h1,
              h2, std::abs(h2 / h1 - 1), v1, v2);
  EXPECT_GT(h1, 3e-3);  // about five layers of 0.9 mm
  EXPECT_LT(std::abs(h2 / h1 - 1), 1e-3);
  EXPECT_LT(std::abs(v2 - v1), 1e-3);
  EXPECT_LT(double(b["final_kinetic_energy_J"]), 1e-8);  // settled
  // The snapshots hold every particle, in the one-process order.
  SnapshotReader sa((dir / "one" / "snapshots.h5").string()), sb((dir / "two" / "snapshots.h5").string());
  ASSERT_EQ(sb.count(), sa.count());
  const Particles pa = sa.particles(sa.count() - 1, 1000), pb = sb.particles(sb.count() - 1, 1000);
  ASSERT_EQ(pa.size(), pb.size());
  int other_id = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) other_id += pa.id[i] != pb.id[i];
  EXPECT_EQ(other_id, 0);
  fs::remove_all(dir);
}

// 512 spheres poured for 0.02 s on 2 ranks with a checkpoint at 0.01 s; resumed from it on 2 ranks:
// the same bits as the uninterrupted run, snapshots and time series.
TEST(MpiDemCli, ResumeOnTwoRanksIsBitwise) {
  const fs::path dir = temp_dir("mpi-dem-resume");
  const std::string args = kSettle +
                           " --set particles.count=512 --set run.duration_s=0.02 --set output.snapshot_every_s=0.005"
                           " --set output.checkpoint_every_s=0.01 --quiet";
  auto r = mpi_cli(2, "run " + args + " --out " + (dir / "two").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(summary(dir / "two")["dem_decomposition"], "slab");
  fs::copy(dir / "two", dir / "resumed", fs::copy_options::recursive);
  fs::remove(dir / "resumed" / "summary.json");
  auto r2 = mpi_cli(2, "resume " + (dir / "resumed").string() + " --quiet");
  ASSERT_EQ(r2.status, 0) << r2.output;
  SnapshotReader b((dir / "two" / "snapshots.h5").string()), c((dir / "resumed" / "snapshots.h5").string());
  ASSERT_EQ(b.count(), 5u);
  ASSERT_EQ(c.count(), b.count());
  long long bad = 0, compared = 0;
  for (std::size_t i = 0; i < b.count(); ++i) {
    const Particles pb = b.particles(i, 1000), pc = c.particles(i, 1000);
    ASSERT_EQ(pb.size(), pc.size());
    for (std::size_t k = 0; k < pb.size(); ++k)
      for (int d = 0; d < 3; ++d) {
        bad += !same_bits(pb.pos[k][d], pc.pos[k][d]) || !same_bits(pb.vel[k][d], pc.vel[k][d]) ||
               !same_bits(pb.omega[k][d], pc.omega[k][d]);
        ++compared;
      }
  }
  std::printf("resume on 2 ranks: %lld of %lld (particle, axis) entries differ in position, velocity or angular velocity\n",
              bad, compared);
  EXPECT_EQ(bad, 0);
  EXPECT_TRUE(slurp(dir / "two" / "timeseries.csv") == slurp(dir / "resumed" / "timeseries.csv"));
  EXPECT_EQ(summary(dir / "two")["steps"], summary(dir / "resumed")["steps"]);
  EXPECT_EQ(summary(dir / "resumed")["dem_decomposition"], "slab");
  fs::remove_all(dir);
}

TEST(MpiDemCli, SlabsThatCannotWorkAreRefusedBeforeAnyWork) {
  const fs::path dir = temp_dir("mpi-dem-bad");
  // z = 2 mm over 2 ranks: 1 mm slabs, thinner than 1.05 d + skin = 1.08 mm.
  auto r = mpi_cli(2, "run " + kSettle + " --set particles.count=64 --set domain.size_m=[0.0288,0.0576,0.002]"
                      " --dem-decomposition slab:z --out " + (dir / "a").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--dem-decomposition"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allowed: mpirun -np 1..1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a"));
  // Slabs asked for a scene with a gas model.
  const std::string gas = std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/teach-bubbles.json";
  r = mpi_cli(2, "run " + gas + " --dem-decomposition slab --out " + (dir / "b").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("slabs need a DEM-only scene"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b"));
  // An unknown mode, on one process too.
  r = cli("run " + kSettle + " --dem-decomposition cubes --out " + (dir / "c").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("allowed replicated, slab, slab:x, slab:y, slab:z"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "c"));
  fs::remove_all(dir);
}
