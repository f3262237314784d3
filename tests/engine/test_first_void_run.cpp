// summary.json's first_void_time_s on a real bedlab-cli run of the teaching preset
// (resources/scenes/teach-bubbles.json, 1 thread, shortened to 0.3 s of simulated time), read
// against the run's own timeseries.csv and against a physical window.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "engine_test_util.h"
#include "metrics/first_void.h"

using namespace bedlab;

namespace {

struct Row {
  double t, present, area;
};

// time_s, bubble_present and bubble_area_fraction of every row of timeseries.csv.
std::vector<Row> read_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  auto index = [&](const std::string& name) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == name) return k;
    ADD_FAILURE() << "no column " << name;
    return std::size_t(0);
  };
  const std::size_t it = index("time_s"), ip = index("bubble_present"), ia = index("bubble_area_fraction");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream rs(line);
    for (std::string x; std::getline(rs, x, ',');) v.push_back(std::strtod(x.c_str(), nullptr));
    rows.push_back({v.at(it), v.at(ip), v.at(ia)});
  }
  return rows;
}

}  // namespace

TEST(FirstVoidRun, TeachBubblesFirstVoidFollowsThePourAndLiesInItsTimeSeries) {
  const auto dir = test::temp_dir("first_void_run");
  const std::string scene = std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/teach-bubbles.json";
  const auto r = test::run_cli("run " + scene + " --set run.duration_s=0.3 --set output.average_from_s=0.2 --set output.hdf5=false --quiet --threads 1 --out " +
                               (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  const Json s = Json::parse(in);
  ASSERT_TRUE(s.contains("first_void_time_s")) << "every run has the bubble metric";
  ASSERT_TRUE(s["first_void_time_s"].is_number()) << s["first_void_time_s"];
  const double t_void = s["first_void_time_s"].get<double>();

  // Consistency with the run's own samples. The pour closes at the first row with
  // bubble_present == 0 from which every row for kVoidFreeHoldS on has bubble_present == 0 too
  // (read forward from the CSV here); the first void lies after it and no later than the first
  // row after it whose area fraction exceeds 5 %, and the row at t_void has an area of at least 5 %.
  const auto rows = read_rows(dir / "out" / "timeseries.csv");
  ASSERT_GT(rows.size(), 100u);
  EXPECT_EQ(rows.front().present, 1.0) << "the random fill's gaps count as voids at t = 0";
  double t_closed = -1, t_exceeds = -1;
  for (std::size_t i = 0; i < rows.size() && t_closed < 0; ++i) {
    bool held = rows[i].present == 0;
    std::size_t k = i;
    for (; held && k < rows.size() && rows[k].t < rows[i].t + kVoidFreeHoldS; ++k) held = rows[k].present == 0;
    if (held && k < rows.size() && rows[k].present == 0) t_closed = rows[i].t;
  }
  ASSERT_GE(t_closed, 0) << "the pour never closed";
  for (const Row& w : rows)
    if (w.t > t_closed && w.area > kFirstVoidMinAreaFraction) {
      t_exceeds = w.t;
      break;
    }
  ASSERT_GE(t_exceeds, 0) << "no area fraction above 5 % after the pour closed";
  EXPECT_GT(t_void, t_closed);
  EXPECT_LE(t_void, t_exceeds);
  bool found = false;
  for (const Row& w : rows)
    if (w.t == t_void) {  // the CSV holds shortest round-trip decimals: exact
      found = true;
      EXPECT_GE(w.area, kFirstVoidMinAreaFraction);
    }
  EXPECT_TRUE(found) << "first_void_time_s " << t_void << " is not a sample time";

  // The physical window. The pour starts 0-30 mm high; its top falls ~16 mm to the ~14 mm bed
  // under gravity (the gas drag on single particles at 0.5 m/s is a small fraction of their
  // weight), which takes ~0.057 s, and until it lands its gaps are not closed, so no void can
  // count before 0.05 s. At U = 0.5 m/s (about 2 U_mf) the excess gas (~0.25 m/s) lifts the
  // landed ~14 mm bed by a void of several d within a few of its rise times (~0.05 s each), so
  // the first void comes well before 0.3 s.
  EXPECT_GT(t_void, 0.05);
  EXPECT_LT(t_void, 0.3);
  std::filesystem::remove_all(dir);
}
