// `bedlab-cli study accuracy --models timestep`: the LBM-DEM time step on a moving bed, from the
// runs of bench/lbm/timestep/run.sh (the quarter Table 1 bed fluidised at 0.4 m/s for 0.35 s at
// several gas.lbm.max_lattice_velocity, pressure split on and off) and the statistics its stats.sh
// wrote (timestep.csv: mean and standard error over 0.15-0.35 s, 4 blocks). Each variant is one
// point per quantity: its mean against the finest unsplit run's, beside the run's wall time. The
// runs take ~2 h of one core together, so the study reads them instead of running them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "common/errors.h"
#include "scene/fields.h"
#include "study_report.h"
#include "study_types.h"

namespace bedlab::cli::study {
namespace {

struct Row {
  std::string variant, split, quantity;
  double ulat = 0, lbm_steps = 0, wall_s = 0, mean = 0, se = 0, diff = 0;
};

const char* label(const std::string& q) {
  if (q == "pressure_drop_Pa") return "gas dP";
  if (q == "bed_height_m") return "bed height";
  if (q == "particle_rms_speed_m_per_s") return "particle rms speed";
  return nullptr;  // the others (dP rms, convection index) are noise-sized: not a relative error
}

}  // namespace

std::vector<Point> read_timestep(const Options& o, const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in)
    throw InputError("--timestep-csv", csv.string() + " cannot be read; make it with bench/lbm/timestep/run.sh OUT_DIR (writes OUT_DIR/timestep.csv)");
  std::string line;
  std::getline(in, line);
  const auto head = split_csv_line(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < head.size(); ++k) col[head[k]] = k;
  for (const char* need : {"variant", "max_lattice_velocity", "pressure_split", "lbm_steps", "wall_s", "quantity", "mean", "se",
                           "diff_over_error"})
    if (!col.count(need)) throw InputError("--timestep-csv", csv.string() + " has no column \"" + need + "\" (not a stats.sh table)");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto f = split_csv_line(line);
    if (f.size() < head.size()) continue;
    Row r;
    r.variant = f[col["variant"]];
    r.split = f[col["pressure_split"]];
    r.quantity = f[col["quantity"]];
    r.ulat = std::strtod(f[col["max_lattice_velocity"]].c_str(), nullptr);
    r.lbm_steps = std::strtod(f[col["lbm_steps"]].c_str(), nullptr);
    r.wall_s = std::strtod(f[col["wall_s"]].c_str(), nullptr);
    r.mean = std::strtod(f[col["mean"]].c_str(), nullptr);
    r.se = std::strtod(f[col["se"]].c_str(), nullptr);
    r.diff = std::strtod(f[col["diff_over_error"]].c_str(), nullptr);
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError("--timestep-csv", csv.string() + " holds no rows");
  // The reference: the first variant (stats.sh compares every row with it).
  const std::string ref = rows.front().variant;
  std::map<std::string, const Row*> ref_of;
  for (const Row& r : rows)
    if (r.variant == ref) ref_of[r.quantity] = &r;
  std::vector<Point> out;
  for (const Row& r : rows) {
    const char* name = label(r.quantity);
    if (!name || r.variant == ref || !ref_of.count(r.quantity)) continue;
    const Row& R = *ref_of[r.quantity];
    Point p;
    p.model = "LBM-DEM moving bed";
    p.problem = "quarter Table 1 bed (384 particles, N = 8) fluidised at 0.4 m/s, means over 0.15-0.35 s";
    p.knob = "max_lattice_velocity";
    char s[64];
    std::snprintf(s, sizeof s, "%g%s", r.ulat, r.split == "none" ? " unsplit" : "");
    p.setting = s;
    p.knob_value = r.ulat;
    p.error_name = std::string(name) + " vs " + R.variant;
    p.measured = r.mean;
    p.reference = R.mean;
    p.error = std::abs(r.mean / R.mean - 1);
    p.load1 = NAN;  // a recorded run: its load average is not in the table
    // The run's own summary (next to the table): threads, DEM steps, whether it finished.
    std::string status = "ok";
    try {
      std::ifstream js(csv.parent_path() / r.variant / "summary.json");
      const Json j = Json::parse(js);
      p.threads = j.value("threads", 0);
      // The runs used 1 or 2 threads: their time as core seconds (wall x threads), so that the
      // points compare (the LBM sweep runs ~1.85x faster on 2 threads).
      p.wall_s = r.wall_s * std::max(1, p.threads);
      p.steps = j.value("steps", 0LL);
      p.sim_time_s = j.value("sim_time_s", 0.0);
      status = j.value("status", std::string("ok"));
    } catch (const std::exception&) {
    }
    char n[320];
    std::snprintf(n, sizeof n,
                  "%.0f LBM steps, %.0f s wall on %d thread%s (the time column: core seconds); %.2f combined standard "
                  "errors from %s (SE %.3g here, %.3g there; %s %.0f s wall)%s",
                  r.lbm_steps, r.wall_s, p.threads, p.threads == 1 ? "" : "s", r.diff, R.variant.c_str(), r.se, R.se, R.variant.c_str(), R.wall_s,
                  status == "ok" ? "" : "; stopped early by the gas speed guard: statistics up to its end");
    p.note = n;
    if (status != "ok") p.setting += " (stopped)";
    out.push_back(p);
    if (o.on_point) o.on_point(p);
  }
  return out;
}

}  // namespace bedlab::cli::study
