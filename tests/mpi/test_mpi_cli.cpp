// bedlab-cli under mpiexec, through the real binaries: a 2-rank LBM-DEM run against the same run on
// one process (outputs within round-off, written once), resume on 2 ranks (bitwise), and a rank
// grid that does not fit (a clear error before any work); a 2-rank checkpoint resumed on one process;
// SIGUSR1 to mpiexec stopping every rank with a checkpoint.
#include <gtest/gtest.h>
#include <signal.h>
#include <csignal>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mpi_cli_util.h"
#include "../lbm/small_lbm_bed.h"
#include "io/checkpoint.h"
#include "io/hdf5_snapshots.h"
#include "scene/scene.h"

using namespace bedlab;
namespace fs = std::filesystem;

namespace {

using test::cli;
using test::mpi_cli;
using test::slurp;
using test::temp_dir;

// 24 frictional spheres in a 4 x 8 x 3 d column at 4 cells per diameter, the gas inlet at 0.3 m/s
// with the pressure split: 0.02 s (or `duration_s`), a snapshot and a checkpoint every 0.01 s.
std::string write_scene(const fs::path& dir, double duration_s = 0.02) {
  Json j = test::small_lbm_bed_json(0.3, true);
  j["name"] = "mpi-cli-bed";
  j["run"] = {{"duration_s", duration_s}, {"dt_fraction_of_collision_time", 0.05}, {"threads", 1}};
  j["output"] = {{"snapshot_every_s", 0.01}, {"checkpoint_every_s", 0.01}};
  const fs::path p = dir / "scene.json";
  std::ofstream(p) << j.dump(2);
  return p.string();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t k = s.find(what); k != std::string::npos; k = s.find(what, k + 1)) ++n;
  return n;
}

}  // namespace

TEST(MpiCli, TwoRanksRunAsOneWithinRoundOffAndResumeBitwise) {
  const fs::path dir = temp_dir("mpi-cli");
  const std::string scene = write_scene(dir);
  auto r1 = cli("run " + scene + " --quiet --out " + (dir / "one").string());
  ASSERT_EQ(r1.status, 0) << r1.output;
  auto r2 = mpi_cli(2, "run " + scene + " --out " + (dir / "two").string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(count_of(r2.output, "wrote "), 1u) << "rank 0 alone reports:\n" << r2.output;
  for (const char* f : {"snapshots.h5", "snapshots.xmf", "timeseries.csv", "summary.json", "checkpoint.h5"})
    EXPECT_TRUE(fs::exists(dir / "two" / f)) << f;

  // The same snapshots to round-off: the gas forces differ from the one-rank sums in their order
  // only (tests/mpi/test_mpi_lbm.cpp), over 0.02 s of a bed where contacts amplify it.
  SnapshotReader a((dir / "one" / "snapshots.h5").string()), b((dir / "two" / "snapshots.h5").string());
  ASSERT_EQ(a.count(), 3u);
  ASSERT_EQ(b.count(), a.count());
  double worst = 0;
  for (std::size_t i = 0; i < a.count(); ++i) {
    EXPECT_EQ(a.times()[i], b.times()[i]);
    const Particles pa = a.particles(i, 1000), pb = b.particles(i, 1000);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(pa.pos[k][c] - pb.pos[k][c]));
  }
  std::printf("2 ranks against 1: largest particle position difference %.3g m over 0.02 s\n", worst);
  EXPECT_LT(worst, 1e-12);  // 1e-9 of a diameter
  std::ifstream sa(dir / "one" / "summary.json"), sb(dir / "two" / "summary.json");
  const Json ja = Json::parse(sa), jb = Json::parse(sb);
  EXPECT_EQ(jb["status"], "ok");
  for (const char* k : {"sim_time_s", "steps"}) EXPECT_EQ(ja[k], jb[k]) << k;

  // Resume on 2 ranks from the checkpoint at 0.01 s: the same bits as the uninterrupted 2-rank run.
  fs::copy(dir / "two", dir / "resumed", fs::copy_options::recursive);
  fs::remove(dir / "resumed" / "summary.json");
  auto r3 = mpi_cli(2, "resume " + (dir / "resumed").string() + " --quiet");
  ASSERT_EQ(r3.status, 0) << r3.output;
  SnapshotReader c((dir / "resumed" / "snapshots.h5").string());
  ASSERT_EQ(c.count(), b.count());
  int bad = 0;
  for (std::size_t i = 0; i < b.count(); ++i) {
    const Particles pb = b.particles(i, 1000), pc = c.particles(i, 1000);
    for (std::size_t k = 0; k < pb.size(); ++k)
      for (int d = 0; d < 3; ++d)
        bad += !same_bits(pb.pos[k][d], pc.pos[k][d]) || !same_bits(pb.vel[k][d], pc.vel[k][d]);
  }
  EXPECT_EQ(bad, 0);
  EXPECT_TRUE(slurp(dir / "two" / "timeseries.csv") == slurp(dir / "resumed" / "timeseries.csv"));

  // The checkpoint holds the whole lattice: one process resumes it too, within round-off.
  fs::copy(dir / "two", dir / "resumed1", fs::copy_options::recursive);
  fs::remove(dir / "resumed1" / "summary.json");
  auto r4 = cli("resume " + (dir / "resumed1").string() + " --quiet");
  ASSERT_EQ(r4.status, 0) << r4.output;
  SnapshotReader e((dir / "resumed1" / "snapshots.h5").string());
  ASSERT_EQ(e.count(), b.count());
  double worst1 = 0;
  const Particles pb = b.particles(b.count() - 1, 1000), pe = e.particles(e.count() - 1, 1000);
  for (std::size_t k = 0; k < pb.size(); ++k)
    for (int d = 0; d < 3; ++d) worst1 = std::max(worst1, std::abs(pb.pos[k][d] - pe.pos[k][d]));
  std::printf("2-rank checkpoint resumed on 1 process: largest position difference %.3g m at the end\n", worst1);
  EXPECT_LT(worst1, 1e-12);
  fs::remove_all(dir);
}

TEST(MpiCli, ARankGridThatDoesNotFitIsRefusedBeforeAnyWork) {
  const fs::path dir = temp_dir("mpi-cli-bad");
  const std::string scene = write_scene(dir);
  // 3 ranks asked for, 2 started.
  auto r = mpi_cli(2, "run " + scene + " --mpi-grid 3x1x1 --out " + (dir / "a").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--mpi-grid"), std::string::npos) << r.output;
  EXPECT_EQ(count_of(r.output, "error:"), 1u) << r.output;
  // Blocks thinner than the halo allows: the 16-node x axis over 8 ranks.
  r = mpi_cli(8, "run " + scene + " --mpi-grid 8x1x1 --out " + (dir / "b").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("thinner than 3 nodes"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "b" / "timeseries.csv"));
  // Without mpirun there is one rank.
  r = cli("run " + scene + " --mpi-grid 2x1x1 --out " + (dir / "c").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("started without mpirun"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "c"));
  fs::remove_all(dir);
}

// SIGUSR1 to mpiexec (the stop signal for an MPI run: Open MPI's mpiexec forwards it to every rank
// at once, where SIGTERM is forwarded only after 1 s and followed by SIGKILL): the ranks agree
// on the step, rank 0 writes a checkpoint of that step and no summary, and a resume on 2 ranks
// continues the run: what was written before the stop is kept as it was, and the rest equals the
// uninterrupted 2-rank run within round-off (a coupled LBM-DEM run on several ranks resumes within
// round-off, not bitwise: docs/known-limits.md).
TEST(MpiCli, Sigusr1ToMpiexecStopsEveryRankWithACheckpointAndResumeContinues) {
  const fs::path dir = temp_dir("mpi-cli-signal");
  const std::string scene = write_scene(dir, 0.04);
  auto ref = mpi_cli(2, "run " + scene + " --quiet --out " + (dir / "ref").string());
  ASSERT_EQ(ref.status, 0) << ref.output;
  // The same run on one process: its gas forces differ from the two ranks' in the order of their
  // sums only, so its distance from `ref` at 0.04 s is round-off grown by this bed (the yardstick
  // for the resumed run below).
  auto one = cli("run " + scene + " --quiet --out " + (dir / "one").string());
  ASSERT_EQ(one.status, 0) << one.output;

  const fs::path out = dir / "stopped", log = dir / "stopped.log";
  const std::string cmd = "exec env " + test::kMpiEnv + test::kMpi + "2 " + BEDLAB_CLI + " run " + scene +
                          " --quiet --out " + out.string();
  pid_t pid = fork();
  if (pid == 0) {
    // Start mpiexec as a batch system would, with the signal neither blocked nor ignored, whatever
    // this test inherited (a CI harness may block signals, and mpiexec would then never see it; a
    // rank that inherits a block lifts it itself: tests/engine/test_cli_resume.cpp).
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    std::signal(SIGUSR1, SIG_DFL);
    if (!std::freopen(log.c_str(), "w", stderr)) _exit(126);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), (char*)nullptr);
    _exit(127);
  }
  // The checkpoint at 0.01 s is on disk and the run is past 0.015 s (1000 samples over 0.04 s).
  auto rows = [&] {
    const std::string c = slurp(out / "timeseries.csv");
    return static_cast<std::size_t>(std::count(c.begin(), c.end(), '\n'));
  };
  const auto t0 = std::chrono::steady_clock::now();
  int st = 0;
  bool ended = false;
  while (!fs::exists(out / "checkpoint.h5") || rows() < 380) {
    if (waitpid(pid, &st, WNOHANG) == pid) { ended = true; break; }
    if (std::chrono::steady_clock::now() - t0 > std::chrono::minutes(5)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_FALSE(ended) << "the run ended before the signal: " << slurp(log);
  kill(pid, SIGUSR1);
  waitpid(pid, &st, 0);
  const std::string said = slurp(log);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) != 0) << "mpiexec reports the stopped ranks";
  EXPECT_EQ(count_of(said, "stopped by signal " + std::to_string(SIGUSR1)), 1u) << "rank 0 alone reports:\n" << said;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const Checkpoint ck = read_checkpoint((out / "checkpoint.h5").string());
  std::printf("mpiexec stopped by SIGUSR1: checkpoint at t = %.6g s (step %lld)\n", ck.time_s,
              static_cast<long long>(ck.step));
  EXPECT_GT(ck.time_s, 0.0148);
  EXPECT_LT(ck.time_s, 0.04);

  auto r = mpi_cli(2, "resume " + out.string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  SnapshotReader a((dir / "ref" / "snapshots.h5").string()), b((out / "snapshots.h5").string()),
      o((dir / "one" / "snapshots.h5").string());
  ASSERT_EQ(a.count(), 5u);
  ASSERT_EQ(b.count(), a.count());
  ASSERT_EQ(o.count(), a.count());
  double yard = 0;
  {
    const std::size_t last = a.count() - 1;
    const Particles pa = a.particles(last, 1000), po = o.particles(last, 1000);
    ASSERT_EQ(pa.size(), po.size());
    for (std::size_t k = 0; k < pa.size(); ++k)
      for (int d = 0; d < 3; ++d) yard = std::max(yard, std::abs(pa.pos[k][d] - po.pos[k][d]));
  }
  int bad = 0;
  double worst = 0;
  for (std::size_t i = 0; i < a.count(); ++i) {
    ASSERT_TRUE(same_bits(a.times()[i], b.times()[i])) << i;
    const Particles pa = a.particles(i, 1000), pb = b.particles(i, 1000);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k)
      for (int d = 0; d < 3; ++d) {
        if (a.times()[i] <= ck.time_s) bad += !same_bits(pa.pos[k][d], pb.pos[k][d]) || !same_bits(pa.vel[k][d], pb.vel[k][d]);
        worst = std::max(worst, std::abs(pa.pos[k][d] - pb.pos[k][d]));
      }
  }
  EXPECT_EQ(bad, 0) << "a snapshot written before the stop changed";
  std::printf("resumed on 2 ranks: largest particle position difference %.3g m at 0.04 s (1 process against 2 "
              "ranks: %.3g m)\n", worst, yard);
  // Round-off from the first step after the resume (1e-16 of the pressure drop), grown by the
  // colliding bed over the 0.024 s after it: no more than the rank count's round-off grows to over
  // the whole 0.04 s (x 10), and below 1e-4 of a diameter (9e-8 m) in any case.
  EXPECT_LT(worst, std::max(10 * yard, 1e-12));
  EXPECT_LT(worst, 9e-8);
  // The rows written before the checkpoint are kept byte for byte, and none is repeated.
  const std::string ca = slurp(dir / "ref" / "timeseries.csv"), cb = slurp(out / "timeseries.csv");
  EXPECT_EQ(std::count(ca.begin(), ca.end(), '\n'), std::count(cb.begin(), cb.end(), '\n'));
  std::istringstream la(ca), lb(cb);
  std::size_t rows_kept = 0;
  for (std::string x, y; std::getline(la, x) && std::getline(lb, y);) {
    if (rows_kept > 0 && std::strtod(x.c_str(), nullptr) > ck.time_s) break;  // (after the header: time_s first)
    EXPECT_EQ(x, y) << "row " << rows_kept;
    ++rows_kept;
  }
  EXPECT_GT(rows_kept, 370u);
  fs::remove_all(dir);
}
