// Nothing is lost, through the real binary (one OpenMP thread):
//  - `bedlab-cli run` is killed with SIGKILL mid-run, after a checkpoint exists;
//    `bedlab-cli resume DIR` finishes it, and the result equals an uninterrupted run bitwise:
//    every snapshot (double-precision particle state) and timeseries.csv byte for byte, so
//    there are no gaps and no duplicate rows or snapshots.
//  - SIGTERM or SIGINT stops it with a checkpoint of the step it stopped at, and the resume
//    equals the uninterrupted run in the same way.
//  - The NaN/Inf watchdog: a state that blows up stops the run with exit status 3 and a message
//    naming the field, the particle and the time, and the last good checkpoint is kept as it was.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_runner.h"
#include "engine_test_util.h"
#include "io/checkpoint.h"
#include "io/hdf5_snapshots.h"

using namespace bedlab;
namespace fs = std::filesystem;

namespace {

using Result = test::CliResult;
Result cli(const std::string& args) { return test::run_cli(args, "OMP_NUM_THREADS=1 "); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// 100 frictional spheres thrown into the box: contacts start and end all the time. 0.1 s is
// 40000 steps, long enough to kill the run between its first checkpoint and its end.
Json scene_json() {
  Json j = test::small_scene(100, 0.1);
  j["packing"] = {{"kind", "random_fill"}, {"seed", 7}, {"initial_speed_m_per_s", 0.2}};
  j["particles"]["material"]["friction"] = 0.5;
  j["run"]["threads"] = 1;
  j["output"] = {{"snapshot_every_s", 0.01}, {"checkpoint_every_s", 0.01}};
  return j;
}

std::string write_scene(const fs::path& dir, const Json& j) {
  auto path = dir / "scene.json";
  std::ofstream(path) << j.dump(2);
  return path.string();
}

std::size_t lines(const fs::path& p) {
  const std::string c = slurp(p);
  return static_cast<std::size_t>(std::count(c.begin(), c.end(), '\n'));
}

// Starts `bedlab-cli run` (its stderr into `log`) and sends it `sig` once a checkpoint is on disk
// and timeseries.csv has `min_lines` lines (rows written after that checkpoint, which the resume
// must cut, not repeat). Returns the wait status, or -1 if the run ended before the signal.
int run_and_signal(const std::string& scene, const fs::path& out, std::size_t min_lines, int sig, const fs::path& log) {
  pid_t pid = fork();
  if (pid == 0) {
    setenv("OMP_NUM_THREADS", "1", 1);
    // Hand the stop signals down blocked, as some CI harnesses and batch wrappers do: the run
    // must unblock them itself.
    sigset_t stops;
    sigemptyset(&stops);
    sigaddset(&stops, SIGINT);
    sigaddset(&stops, SIGTERM);
    sigaddset(&stops, SIGUSR1);
    sigprocmask(SIG_BLOCK, &stops, nullptr);
    if (!std::freopen(log.c_str(), "w", stderr)) _exit(126);
    execl(BEDLAB_CLI, BEDLAB_CLI, "run", scene.c_str(), "--quiet", "--threads", "1", "--out", out.c_str(), (char*)nullptr);
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  int st = 0;
  while (!fs::exists(out / "checkpoint.h5") || lines(out / "timeseries.csv") < min_lines) {
    if (waitpid(pid, &st, WNOHANG) == pid) return -1;  // ended before any checkpoint
    if (std::chrono::steady_clock::now() - t0 > std::chrono::minutes(5)) break;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  kill(pid, sig);
  waitpid(pid, &st, 0);
  return st;
}

// True if the process was killed (not finished on its own).
bool run_and_kill(const std::string& scene, const fs::path& out, std::size_t min_lines) {
  const int st = run_and_signal(scene, out, min_lines, SIGKILL, out.parent_path() / "kill.log");
  return st != -1 && WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL;
}

// The resumed run in `b` against the uninterrupted one in `a`: every snapshot (same times, no gap
// or duplicate, same bits) and timeseries.csv byte for byte.
void expect_same_run(const fs::path& a_dir, const fs::path& b_dir, double ckpt_time_s) {
  SnapshotReader a((a_dir / "snapshots.h5").string()), b((b_dir / "snapshots.h5").string());
  ASSERT_EQ(a.count(), 11u);
  ASSERT_EQ(b.count(), a.count());
  for (std::size_t i = 0; i < a.count(); ++i) {
    ASSERT_TRUE(same_bits(a.times()[i], b.times()[i])) << i;
    const Particles pa = a.particles(i, 1000), pb = b.particles(i, 1000);
    ASSERT_EQ(pa.size(), pb.size());
    int bad = 0;
    for (std::size_t k = 0; k < pa.size(); ++k)
      for (int c = 0; c < 3; ++c)
        bad += !(same_bits(pa.pos[k][c], pb.pos[k][c]) && same_bits(pa.vel[k][c], pb.vel[k][c]) &&
                 same_bits(pa.omega[k][c], pb.omega[k][c]));
    EXPECT_EQ(bad, 0) << "snapshot " << i << " at t = " << a.times()[i] << " s (checkpoint at " << ckpt_time_s << " s)";
  }
  // 1000 rows + header; rows written after the checkpoint were cut, not duplicated.
  const std::string csv_a = slurp(a_dir / "timeseries.csv"), csv_b = slurp(b_dir / "timeseries.csv");
  EXPECT_EQ(std::count(csv_a.begin(), csv_a.end(), '\n'), 1002);  // header + t = 0 + 1000 samples
  EXPECT_TRUE(csv_a == csv_b) << "timeseries.csv differs from the uninterrupted run's";
}

}  // namespace

TEST(CliResume, KilledRunResumedEqualsTheUninterruptedRunBitwise) {
  auto dir = test::temp_dir("cli_resume");
  const std::string scene = write_scene(dir, scene_json());
  auto r = cli("run " + scene + " --quiet --threads 1 --out " + (dir / "ref").string());
  ASSERT_EQ(r.status, 0) << r.output;

  // Checkpoints every 10 ms, 100 samples between them: kill half-way to the second one.
  ASSERT_TRUE(run_and_kill(scene, dir / "killed", 150)) << "the run finished before it could be killed";
  ASSERT_FALSE(fs::exists(dir / "killed" / "summary.json"));
  const Checkpoint ck = read_checkpoint((dir / "killed" / "checkpoint.h5").string());
  EXPECT_GT(ck.time_s, 0.0);
  EXPECT_LT(ck.time_s, 0.1);
  const std::size_t rows_at_kill = lines(dir / "killed" / "timeseries.csv");
  std::printf("SIGKILLed with the checkpoint at t = %g s on disk (%zu csv lines); resuming to 0.1 s\n", ck.time_s,
              rows_at_kill);
  r = cli("resume " + (dir / "killed").string() + " --quiet --threads 1");
  ASSERT_EQ(r.status, 0) << r.output;

  // Snapshots at t = 0, 10, ..., 100 ms and the time series, as the uninterrupted run's.
  expect_same_run(dir / "ref", dir / "killed", ck.time_s);
  std::ifstream sa(dir / "ref" / "summary.json"), sb(dir / "killed" / "summary.json");
  Json ja = Json::parse(sa), jb = Json::parse(sb);
  EXPECT_EQ(jb["status"], "ok");
  EXPECT_EQ(ja["sim_time_s"], jb["sim_time_s"]);
  // Every figure of summary.json that is not a wall-clock cost equals the uninterrupted run's:
  // the time averages (and a sweep's dP(U) table) span the rows before the checkpoint too.
  int compared = 0;
  for (auto it = ja.begin(); it != ja.end(); ++it) {
    const std::string& k = it.key();
    if (k.find("wall") != std::string::npos || k == "cost_per_effect" || k == "particle_steps_per_s" || k == "run_segments")
      continue;
    EXPECT_EQ(it.value(), jb[k]) << "summary.json field " << k << " differs after the resume";
    ++compared;
  }
  EXPECT_GT(compared, 10);
  fs::remove_all(dir);
}

// SIGTERM (a batch system's stop), SIGINT (Ctrl-C) and SIGUSR1 (the one for mpiexec) end the run after the current step with a
// checkpoint of that step, exit status 128 + the signal, no summary.json and a message saying how
// to go on; `resume` then finishes it as if it had never stopped.
TEST(CliResume, SignalStopsWithACheckpointOfThatStepAndResumeEqualsTheUninterruptedRun) {
  auto dir = test::temp_dir("cli_signal");
  const std::string scene = write_scene(dir, scene_json());
  auto r = cli("run " + scene + " --quiet --threads 1 --out " + (dir / "ref").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (int sig : {SIGTERM, SIGINT, SIGUSR1}) {
    const fs::path out = dir / ("stopped-" + std::to_string(sig));
    fs::create_directories(out);
    // Checkpoints every 10 ms, 100 samples between them: stop half-way to the second one.
    const int st = run_and_signal(scene, out, 150, sig, dir / "stop.log");
    ASSERT_NE(st, -1) << "the run finished before the signal";
    ASSERT_TRUE(WIFEXITED(st)) << "killed by the signal instead of stopping: " << slurp(dir / "stop.log");
    EXPECT_EQ(WEXITSTATUS(st), 128 + sig);
    const std::string log = slurp(dir / "stop.log");
    EXPECT_NE(log.find("stopped by signal " + std::to_string(sig)), std::string::npos) << log;
    EXPECT_NE(log.find("bedlab-cli resume " + out.string()), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    // The checkpoint is of the step it stopped at, past the last scheduled one (10 ms) and past
    // the last row it had written when the signal came (min. 150 lines: t >= 0.0148 s).
    const Checkpoint ck = read_checkpoint((out / "checkpoint.h5").string());
    EXPECT_GT(ck.time_s, 0.0148);
    EXPECT_LT(ck.time_s, 0.1);
    std::printf("signal %d: checkpoint at t = %.6g s (step %lld)\n", sig, ck.time_s, static_cast<long long>(ck.step));
    r = cli("resume " + out.string() + " --quiet --threads 1");
    ASSERT_EQ(r.status, 0) << r.output;
    expect_same_run(dir / "ref", out, ck.time_s);
    // The summary's clock covers both segments: the wall time of the stopped one came with the
    // checkpoint, and the speeds are the whole run's.
    std::ifstream sj(out / "summary.json");
    const Json j = Json::parse(sj);
    EXPECT_EQ(j["run_segments"], 2);
    EXPECT_GT(j["wall_time_s"].get<double>(), j["segment_wall_time_s"].get<double>());
    EXPECT_NEAR(j["sim_s_per_wall_s"].get<double>(), j["sim_time_s"].get<double>() / j["wall_time_s"].get<double>(),
                1e-12 * j["sim_s_per_wall_s"].get<double>());
  }
  std::ifstream sr(dir / "ref" / "summary.json");
  const Json jr = Json::parse(sr);
  EXPECT_EQ(jr["run_segments"], 1);
  EXPECT_EQ(jr["wall_time_s"], jr["segment_wall_time_s"]);
  fs::remove_all(dir);
}

TEST(CliResume, WatchdogStopsNamingFieldParticleAndTimeAndKeepsTheCheckpoint) {
  auto dir = test::temp_dir("cli_watchdog");
  Json j = scene_json();
  j["run"]["duration_s"] = 0.02;
  const std::string scene = write_scene(dir, j);
  auto r = cli("run " + scene + " --quiet --threads 1 --out " + (dir / "run").string());
  ASSERT_EQ(r.status, 0) << r.output;
  // Make the checkpointed state blow up on the next step: particle 17 moved to x = 1e308 m (finite,
  // so the checkpoint accepts it); the x_max wall spring k_n (r - gap) = 1e3 x 1e308 N overflows
  // to +inf and so does the velocity after the kick.
  const fs::path ckpt = dir / "run" / "checkpoint.h5";
  Checkpoint ck = read_checkpoint(ckpt.string());
  ck.particles.pos[17].x = 1e308;
  write_checkpoint(ckpt.string(), ck.particles, ck.time_s, ck.step, ck.scene, ck.extra_state);
  const std::string good = slurp(ckpt);
  std::size_t snaps_to_ckpt = 0;  // snapshots up to the checkpoint time: the resume keeps exactly these
  for (double t : SnapshotReader((dir / "run" / "snapshots.h5").string()).times()) snaps_to_ckpt += t <= ck.time_s;
  ASSERT_GE(snaps_to_ckpt, 2u);

  r = cli("resume " + (dir / "run").string() + " --quiet --threads 1");
  std::printf("resume of the broken state: exit %d, %s", r.status, r.output.c_str());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("non-finite particle velocity"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle id " + std::to_string(ck.particles.id[17])), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(step " + std::to_string(ck.step + 1) + ")"), std::string::npos) << r.output;  // the first step
  EXPECT_NE(r.output.find("checkpoint"), std::string::npos) << r.output;  // says what is kept
  // The last good checkpoint is kept byte for byte, and every snapshot up to it.
  EXPECT_TRUE(slurp(ckpt) == good) << "the checkpoint changed after the numerical failure";
  EXPECT_EQ(SnapshotReader((dir / "run" / "snapshots.h5").string()).count(), snaps_to_ckpt);
  std::ifstream in(dir / "run" / "summary.json");
  Json s = Json::parse(in);
  EXPECT_EQ(s["status"], "numerical_failure");
  EXPECT_NE(s["failure"].get<std::string>().find("particle velocity"), std::string::npos);
  fs::remove_all(dir);
}

// Resume from what cannot be trusted is refused with exit status 2 and a message naming the file
// and the problem: a truncated checkpoint, and a checkpoint whose scene is of another version.
TEST(CliResume, DamagedOrOtherVersionCheckpointIsRefusedClearly) {
  auto dir = test::temp_dir("cli_resume_bad");
  Json j = scene_json();
  Particles p;
  p.resize(4000);
  for (int i = 0; i < 4000; ++i) {
    p.set_sphere(i, 1e-3, 1000);
    p.pos[i] = {1e-6 * i, 0.001, 0.0015};
    p.id[i] = i;
  }
  fs::create_directories(dir / "cut");
  write_checkpoint((dir / "cut" / "checkpoint.h5").string(), p, 0.01, 10, j);
  fs::resize_file(dir / "cut" / "checkpoint.h5", fs::file_size(dir / "cut" / "checkpoint.h5") / 2);
  auto r = cli("resume " + (dir / "cut").string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.h5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;

  j["version"] = 2;  // a scene written by another bedlab
  fs::create_directories(dir / "v2");
  write_checkpoint((dir / "v2" / "checkpoint.h5").string(), p, 0.01, 10, j);
  r = cli("resume " + (dir / "v2").string() + " --quiet");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("version"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("another version"), std::string::npos) << r.output;
  fs::remove_all(dir);
}
