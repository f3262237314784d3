// bedlab-cli as a user runs it: exit codes, messages naming the field, the files a run writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli_runner.h"
#include "engine_test_util.h"
#include "io/hdf5_snapshots.h"

using namespace bedlab;

namespace {

using Result = test::CliResult;
Result cli(const std::string& args) { return test::run_cli(args, ""); }

std::string write_scene(const std::filesystem::path& dir, const Json& j) {
  auto path = dir / "scene.json";
  std::ofstream(path) << j.dump(2);
  return path.string();
}

TEST(Cli, BadInputExitsTwoNamingTheField) {
  auto dir = test::temp_dir("cli_bad");
  std::string scene = write_scene(dir, test::small_scene());
  EXPECT_EQ(cli("").status, 2);
  auto r = cli("frobnicate");
  EXPECT_EQ(r.status, 2);
  r = cli("run " + scene + " --bogus 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--bogus"), std::string::npos) << r.output;
  r = cli("run " + scene + " --set particles.material.restitution=1.5 --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("particles.material.restitution"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(0, 1]"), std::string::npos) << r.output;
  r = cli("run " + scene + " --threads lots");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
  r = cli("run " + scene + " --png-every 0.01 --png-size 10x10");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--png-size"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[64, 8192]"), std::string::npos) << r.output;
  r = cli("resume " + (dir / "no_such_run").string());  // no checkpoint there
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("checkpoint.h5"), std::string::npos) << r.output;
  r = cli("render " + scene);  // a JSON file is not an HDF5 snapshot file
  EXPECT_EQ(r.status, 2);
  // Half storage is an option of the AA lattice in float: refused before any work otherwise.
  for (const char* bad : {"--cube 16 --aa-storage float16 --precision float",
                          "--cube 16 --aa --aa-storage float16 --precision double", "--cube 16 --aa --aa-storage half"}) {
    r = cli(std::string("bench lbm ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.output.find("--aa-storage"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("mlups"), std::string::npos) << "ran before refusing: " << r.output;
  }
  EXPECT_EQ(cli("run --help").status, 0);
  std::filesystem::remove_all(dir);
}

TEST(Cli, RunWritesSummarySnapshotsAndTimeSeries) {
  auto dir = test::temp_dir("cli_run");
  Json j = test::small_scene(60, 0.004);
  j["output"] = {{"snapshot_every_s", 0.001}};
  std::string scene = write_scene(dir, j);
  auto r = cli("run " + scene + " --quiet --threads 1 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  Json s = Json::parse(in);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_NEAR(s["sim_time_s"].get<double>(), 0.004, s["dt_s"].get<double>());
  for (const char* k : {"bed_height_m", "bed_void_fraction", "wall_time_s", "cost_per_effect", "effects", "scene"})
    EXPECT_TRUE(s.contains(k)) << k;
  int built = 0;
  for (const auto& e : s["effects"]) built += e["built"].get<bool>();
  EXPECT_EQ(built, 5);  // gravity, friction, rotation, contacts, walls; no gas
  EXPECT_GE(s["effects"].size(), 10u);  // every registered effect is listed, built or not, with why
  EXPECT_EQ(s["scene"]["particles"]["count"], 60);
  SnapshotReader snaps((dir / "out" / "snapshots.h5").string());
  EXPECT_EQ(snaps.count(), 5u);  // t = 0, 1, 2, 3, 4 ms
  EXPECT_NEAR(snaps.times().back(), 0.004, 1e-5);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "snapshots.xmf"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "timeseries.csv"));
  std::filesystem::remove_all(dir);
}

// The gas model reports its figures (drag_K, pressure_drop_Pa, lbm_tau, ...) only from its first
// step on, after the t = 0 row: they still get columns in timeseries.csv, and the CSV's own mean
// of drag_K over the averaging window is the summary's drag_K (to 1e-9: the same samples).
TEST(Cli, GasDiagnosticsThatStartAfterTheFirstRowGetTimeSeriesColumns) {
  auto dir = test::temp_dir("cli_gas_csv");
  const std::string scene = std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/periodic-array.json";
  auto r = cli("run " + scene + " --quiet --threads 1 --set gas.lbm.cells_per_diameter=6 --set run.duration_s=0.004 " +
               "--set output.average_from_s=0.002 --set output.snapshot_every_s=0.004 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "out" / "timeseries.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  for (const char* k : {"drag_K", "pressure_drop_Pa", "lbm_tau", "solid_fraction"})
    EXPECT_NE(std::find(cols.begin(), cols.end(), k), cols.end()) << "no column " << k << " in: " << header;
  const auto k_col = std::find(cols.begin(), cols.end(), "drag_K") - cols.begin();
  double sum = 0;
  int n = 0, rows = 0;
  while (std::getline(in, line)) {
    std::stringstream rs(line);
    std::vector<double> v;
    for (std::string x; std::getline(rs, x, ',');) v.push_back(std::strtod(x.c_str(), nullptr));
    ASSERT_EQ(v.size(), cols.size()) << line;
    ++rows;
    if (v[0] >= 0.002 && std::isfinite(v[k_col])) { sum += v[k_col]; ++n; }
  }
  EXPECT_GT(rows, 100);
  ASSERT_GT(n, 0);
  std::ifstream js(dir / "out" / "summary.json");
  const Json s = Json::parse(js);
  ASSERT_TRUE(s.contains("drag_K"));
  EXPECT_NEAR(sum / n, s["drag_K"].get<double>(), 1e-9 * std::abs(s["drag_K"].get<double>()));
  std::filesystem::remove_all(dir);
}

TEST(Cli, ExplainSaysWhyAnEffectIsOff) {
  auto dir = test::temp_dir("cli_explain");
  Json j = test::small_scene();
  j["particles"]["material"]["friction"] = 0.0;
  auto r = cli("scene explain " + write_scene(dir, j) + " --steps 50");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("[ off ] friction"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ms/step"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
