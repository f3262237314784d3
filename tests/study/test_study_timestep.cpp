// `bedlab-cli study accuracy --models timestep` on a table in the format of
// bench/lbm/timestep/stats.sh: every variant but the first becomes one row per quantity with the
// relative error of its mean against the first variant's (the independent number: the means the
// test wrote), the run's core seconds (wall x threads from its summary.json), and a variant that
// stopped early is marked; a missing table is refused naming the flag.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;

int run(const std::string& args, std::string& out) {
  FILE* p = popen((std::string(BEDLAB_CLI) + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

TEST(StudyTimestep, RowsAreTheVariantsAgainstTheFirstInCoreSeconds) {
  const fs::path dir = fs::temp_directory_path() / ("bedlab_study_ts_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "fine");
  fs::create_directories(dir / "coarse");
  std::ofstream(dir / "timestep.csv")
      << "variant,max_lattice_velocity,pressure_split,remap_distance_cells,lbm_steps,wall_s,quantity,mean,se,diff_over_error\n"
         "fine,0.025,none,0.1,1000,100,pressure_drop_Pa,40,1,nan\n"
         "fine,0.025,none,0.1,1000,100,bed_height_m,0.008,0.0002,nan\n"
         "fine,0.025,none,0.1,1000,100,convection_index_m_per_s,0.001,0.0005,nan\n"
         "coarse,0.05,feedback,0.1,500,30,pressure_drop_Pa,41,1,0.7\n"
         "coarse,0.05,feedback,0.1,500,30,bed_height_m,0.0072,0.0002,-2.8\n"
         "coarse,0.05,feedback,0.1,500,30,convection_index_m_per_s,-0.001,0.0005,-2.8\n";
  std::ofstream(dir / "coarse" / "summary.json") << R"({"status": "numerical_failure", "threads": 2, "steps": 1500})";
  std::string out;
  ASSERT_EQ(run("study accuracy --models timestep --timestep-csv " + (dir / "timestep.csv").string() + " --out " +
                    (dir / "study").string(),
                out),
            0)
      << out;
  std::ifstream f(dir / "study" / "accuracy.csv");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string csv = ss.str();
  // Two rows (dP, bed height; the convection index is noise-sized, not a relative error).
  EXPECT_NE(csv.find("gas dP vs fine"), std::string::npos) << csv;
  EXPECT_NE(csv.find("bed height vs fine"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("convection"), std::string::npos) << csv;
  EXPECT_NE(csv.find("0.05 (stopped)"), std::string::npos) << csv;
  // Relative errors 41/40 - 1 = 2.5 % and 0.0072/0.008 - 1 = -10 %; time 30 s x 2 threads.
  std::istringstream lines(csv);
  std::string line;
  int seen = 0;
  while (std::getline(lines, line)) {
    if (line.find("vs fine") == std::string::npos) continue;
    ++seen;
    const bool dp = line.find("gas dP") != std::string::npos;
    EXPECT_NE(line.find(dp ? ",0.025," : ",0.1,"), std::string::npos) << line;  // the error column
    EXPECT_NE(line.find(",60,"), std::string::npos) << line;                     // core seconds
  }
  EXPECT_EQ(seen, 2);
  out.clear();
  EXPECT_EQ(run("study accuracy --models timestep --timestep-csv " + (dir / "none.csv").string() + " --out " +
                    (dir / "study2").string(),
                out),
            2);
  EXPECT_NE(out.find("--timestep-csv"), std::string::npos) << out;
  fs::remove_all(dir);
}
