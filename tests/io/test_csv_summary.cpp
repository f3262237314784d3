// CSV time series (values read back bitwise, rows on disk as soon as written) and the atomic
// JSON writer (complete file or the previous one, no temp left behind).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/summary_json.h"
#include "io_test_util.h"

namespace bedlab {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(Csv, HeaderAndRowsReadBackExactly) {
  test::TempDir dir;
  const std::string path = dir.file("series.csv");
  const std::vector<double> r1{0.0, 0.1 + 0.2, 412.75}, r2{1.0 / 3.0, -2.5e-300, 6.02214076e23};
  CsvWriter w(path, {"time_s", "bed_height_m", "pressure_drop_Pa"});
  w.row(r1);
  // Flushed per row: another reader sees it before the writer closes.
  EXPECT_EQ(lines_of(test::slurp(path)).size(), 2u);
  w.row(r2);
  w.row({std::nan(""), INFINITY, -INFINITY});
  const auto lines = lines_of(test::slurp(path));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "time_s,bed_height_m,pressure_drop_Pa");
  EXPECT_EQ(lines[3], "nan,inf,-inf");
  for (int r = 0; r < 2; ++r) {
    const std::vector<double>& want = r == 0 ? r1 : r2;
    std::istringstream cells(lines[r + 1]);
    std::string cell;
    for (double v : want) {
      ASSERT_TRUE(std::getline(cells, cell, ','));
      EXPECT_TRUE(test::same_bits(std::strtod(cell.c_str(), nullptr), v)) << cell;
    }
  }
  EXPECT_EQ(w.rows(), 3u);
}

TEST(Csv, RejectsBadColumnsAndRows) {
  test::TempDir dir;
  const std::string path = dir.file("bad.csv");
  EXPECT_THROW(CsvWriter(path, {}), InputError);
  EXPECT_THROW(CsvWriter(path, {"time_s", "a,b"}), InputError);
  EXPECT_THROW(CsvWriter(path, {"time_s", ""}), InputError);
  CsvWriter w(path, {"time_s", "u_m_per_s"});
  try {
    w.row({1.0});
    ADD_FAILURE() << "short row accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvWriter(dir.file("no/such/dir.csv"), {"time_s"}), InputError);
}

TEST(SummaryJson, WritesAtomicallyAndReplaces) {
  test::TempDir dir;
  const std::string path = dir.file("summary.json");
  Json first = {{"bed_height_m", 0.0261}, {"bed_void_fraction", 0.42}, {"effects", {"gravity", "contacts"}}};
  write_json_atomic(path, first);
  EXPECT_EQ(Json::parse(test::slurp(path)), first);
  Json second = first;
  second["sim_time_s"] = 0.5;
  write_json_atomic(path, second);
  EXPECT_EQ(Json::parse(test::slurp(path)), second);
  EXPECT_FALSE(std::filesystem::exists(io::temp_path_for(path)));
  EXPECT_EQ(test::slurp(path).back(), '\n');
  try {
    write_json_atomic(dir.file("missing/summary.json"), first);
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/summary.json"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Json::parse(test::slurp(path)), second);
}

}  // namespace
}  // namespace bedlab
