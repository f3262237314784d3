#include "study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "scene/quality_presets.h"

namespace bedlab::cli::study {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A Markdown table cell: '|' would end the cell.
std::string cell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string num(double v, const char* fmt = "%.4g") {
  char b[48];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

// Notes the numbers call for (data-driven, so a rerun after a fix drops them).
std::string findings(const std::vector<Point>& pts) {
  std::ostringstream s;
  const Point* finest = nullptr;
  for (const auto& p : pts)
    if (p.model == "LBM-DEM" && p.error_name.rfind("bed force", 0) == 0 && (!finest || p.knob_value > finest->knob_value))
      finest = &p;
  if (finest && finest->error > 0.3)
    s << "\n**Note (LBM packed bed):** at the finest resolution run (N = " << finest->setting << ") the fluid force "
      << "on the frozen FCC bed is " << num(100 * finest->measured / finest->reference, "%.3g")
      << " % of Ergun; tests/lbm/test_packed_bed.cpp (the same bed) expects within 15 %. The periodic-array drag "
         "in the same build is within " << num(100 * [&] {
           double best = 1;
           for (const auto& p : pts)
             if (p.model == "LBM-DEM" && p.error_name.rfind("drag K", 0) == 0) best = std::min(best, p.error);
           return best;
         }(), "%.2g") << " % of Zick & Homsy, so the bed case (inlet/outlet, many particles) is where to look.\n";
  return s.str();
}

}  // namespace

bool on_pareto_front(const std::vector<Point>& pts, std::size_t i) {
  const Point& a = pts[i];
  for (std::size_t j = 0; j < pts.size(); ++j) {
    const Point& b = pts[j];
    if (j == i || b.model != a.model || b.error_name != a.error_name) continue;
    if (b.wall_s <= a.wall_s && b.error <= a.error && (b.wall_s < a.wall_s || b.error < a.error)) return false;
  }
  return true;
}

void write_csv(const std::vector<Point>& pts, const Machine& m, const std::filesystem::path& file) {
  std::ofstream f(file);
  if (!f) throw InputError("--out", "cannot write " + file.string());
  f << "model,problem,knob,setting,knob_value,error_measure,measured,reference,rel_error,wall_s,dem_steps,"
       "sim_time_s,threads,load_1min,cpu,pareto,note\n";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    f << csv_field(p.model) << ',' << csv_field(p.problem) << ',' << csv_field(p.knob) << ',' << csv_field(p.setting)
      << ',' << p.knob_value << ',' << csv_field(p.error_name) << ',' << num(p.measured, "%.8g") << ','
      << num(p.reference, "%.8g") << ',' << num(p.error, "%.6g") << ',' << num(p.wall_s, "%.6g") << ',' << p.steps
      << ',' << num(p.sim_time_s, "%.6g") << ',' << p.threads << ',' << p.load1 << ',' << csv_field(m.cpu) << ','
      << (on_pareto_front(pts, i) ? 1 : 0) << ',' << csv_field(p.note) << '\n';
  }
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool q = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (q) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') q = false;
      else cur += c;
    } else if (c == '"') q = true;
    else if (c == ',') out.push_back(cur), cur.clear();
    else cur += c;
  }
  out.push_back(cur);
  return out;
}

std::vector<Point> read_csv(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f) throw InputError("--replot", "cannot read " + file.string());
  std::string line;
  auto next_line = [&] {
    if (!std::getline(f, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    return true;
  };
  next_line();
  const auto head = split_csv_line(line);
  std::vector<Point> pts;
  int n = 1;
  while (next_line()) {
    ++n;
    if (line.empty()) continue;
    const auto c = split_csv_line(line);
    if (c.size() != head.size())
      throw InputError("--replot", file.string() + " line " + std::to_string(n) + ": " + std::to_string(c.size()) +
                                       " fields, the header has " + std::to_string(head.size()));
    std::map<std::string, std::string> m;
    for (std::size_t i = 0; i < head.size(); ++i) m[head[i]] = c[i];
    try {
      Point p{m.at("model"), m.at("problem"), m.at("knob"), m.at("setting"), std::stod(m.at("knob_value")),
              m.at("error_measure"), std::stod(m.at("measured")), std::stod(m.at("reference"))};
      p.error = std::stod(m.at("rel_error"));
      p.wall_s = std::stod(m.at("wall_s"));
      p.steps = std::stoll(m.at("dem_steps"));
      p.sim_time_s = std::stod(m.at("sim_time_s"));
      p.threads = std::stoi(m.at("threads"));
      p.load1 = std::stod(m.at("load_1min"));
      p.note = m.at("note");
      pts.push_back(p);
    } catch (const std::exception&) {
      throw InputError("--replot", file.string() + " line " + std::to_string(n) + ": a field is missing or not a number");
    }
  }
  return pts;
}

std::string machine_markdown(const Machine& m, bool quick) {
  std::ostringstream s;
  s << "| | |\n|---|---|\n"
    << "| date | " << m.date_utc << " |\n"
    << "| CPU | " << m.cpu << " (" << m.hw_threads << " logical CPUs) |\n"
    << "| OpenMP threads | " << m.omp_threads << " |\n"
    << "| load average (1/5/15 min) at start | " << m.load_start << " |\n"
    << "| load average at end | " << m.load_end << " |\n"
    << "| mode | " << (quick ? "--quick (reduced ranges)" : "full ranges") << " |\n";
  if (!m.kept_from.empty())
    s << "| rows of the models not rerun | from " << m.kept_from << " (their own load and threads are in each row) |\n";
  return s.str();
}

std::string markdown_tables(const std::vector<Point>& pts) {
  std::ostringstream s;
  std::vector<std::string> models;
  for (const auto& p : pts)
    if (std::find(models.begin(), models.end(), p.model) == models.end()) models.push_back(p.model);
  for (const auto& model : models) {
    s << "\n### " << model << "\n\n"
      << "| knob | setting | error measure | measured | reference | error | wall s | DEM steps | threads | load | note |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Point& p = pts[i];
      if (p.model != model) continue;
      s << "| " << cell(p.knob) << " | " << cell(p.setting) << " | " << cell(p.error_name) << " | " << num(p.measured, "%.5g") << " | "
        << num(p.reference, "%.5g") << " | " << num(100 * p.error, "%.3g") << " %" << (on_pareto_front(pts, i) ? " *" : "")
        << " | " << num(p.wall_s, "%.3g") << " | " << p.steps << " | " << p.threads << " | " << num(p.load1, "%.2f")
        << " | " << cell(p.problem + "; " + p.note) << " |\n";
    }
  }
  s << "\n`*`: on the Pareto front of its model and error measure (no other point is both faster and more "
       "accurate).\n";
  return s.str();
}

std::string accuracy_doc(const std::vector<Point>& pts, const Machine& m, bool quick,
                         const std::vector<std::string>& chart_files) {
  std::ostringstream s;
  s << "# What accuracy costs in time\n\n"
    << "Generated by `bedlab-cli study accuracy" << (quick ? " --quick" : "") << " --doc docs/accuracy-cost.md` "
    << "(code: `app/cli/study_*.cpp`); do not edit by hand, rerun it. Every wall time below is measured "
       "(`std::chrono::steady_clock` around building the simulation and running it), on this machine:\n\n"
    << machine_markdown(m, quick)
    << "\nThe machine is shared (the load average is in every row): absolute times are only comparable "
       "within one run; ratios between rows of one run are what the study shows.\n\n"
    << "## Reference problems (the independent numbers)\n\n"
    << "- **DEM**: a head-on two-particle collision (d = 0.9 mm, k_n = 1000 N/m, e = 0.9, closing speed "
       "0.2 m/s, 4 impact phases within a step): rebound/approach speed vs the set restitution; the peak overlap "
       "vs the damped oscillator x'' = -(x + 2 eta x') integrated with RK4 at 1e5 steps per unit time; one particle "
       "resting on the floor: overlap vs m g / k_n.\n"
    << "- **LBM-DEM**: one fixed sphere in a periodic cube (simple-cubic array, phi ~ 0.12, body force 0.2 Pa/m, "
       "Stokes regime): K = F / (6 pi mu a U) vs Zick & Homsy (1982) through the Sangani & Acrivos series, run "
       "until K changes < 2e-4 per ms; a frozen FCC bed (eps = 0.427, 2 x 6 x 2 FCC cells = 96 spheres, x/z "
       "periodic, U = 0.05 m/s, the packing of tests/lbm/test_packed_bed): particle force / area vs Ergun (1952), "
       "N chosen so the FCC cell spans whole lattice nodes.\n"
    << "- **LBM PSM**: the drag of the partially saturated cells alone, on simple-cubic arrays (one fixed sphere "
       "in a periodic cube of L cells, d = L (6 phi / pi)^(1/3) so phi is exact, body force, Re_p = 0.01, tau 0.52 "
       "set directly, run to steady state): K vs Zick & Homsy (1982) Table 2, for the shipped gas.lbm defaults "
       "and the sets they were chosen against. The whole convergence study (solid terms, fraction methods, "
       "sampling depths, collisions, two tau, sphere positions, orders of convergence) is in "
       "[accuracy/psm-convergence.md](accuracy/psm-convergence.md).\n"
    << "- **CFD-DEM**: a frozen simple-cubic bed (eps = 0.476, 32 x 12 x 6 spheres in a 32 x 41 x 6 d box, "
       "U = 0.1 m/s): pressure drop vs Ergun, and for the Beetstra rows vs Beetstra's own uniform-bed gradient "
       "(the grid and mapping error alone); a fluidised bed (600 particles, U = 0.4 m/s): time-averaged pressure drop vs the buoyant "
       "bed weight per area. Part of the Ergun error is the drag law itself (Beetstra and Di Felice are "
       "not Ergun), so the cell-size rows show how the error moves, not a convergence to zero.\n"
    << "- **LBM-DEM moving bed** (`--models timestep`): the quarter Table 1 bed (384 particles, 7.2 x 14.4 x 5.4 mm, "
       "N = 8) fluidised at 0.4 m/s for 0.35 s at several gas.lbm.max_lattice_velocity, with and without the "
       "pressure split (bench/lbm/timestep/run.sh; its runs are read, not rerun): the mean gas pressure drop, "
       "bed height and particle rms speed over 0.15-0.35 s (4 blocks) against the finest unsplit run; the "
       "note gives the difference in combined standard errors, the part of the error that is not noise.\n\n"
    << "## Results\n" << markdown_tables(pts) << findings(pts) << "\n## Charts (relative error [%] vs wall time [s], log axes)\n\n";
  if (chart_files.empty()) s << "(this build has no headless renderer: no PNG charts)\n";
  for (const auto& f : chart_files) s << "![" << f << "](" << f << ")\n\n";
  s << "\n## GUI quality presets\n\n" << presets_markdown();
  return s.str();
}

}  // namespace bedlab::cli::study
