// CSV rows, tables, orders of convergence and charts of the PSM convergence study.
#include "study_psm_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/correlations.h"
#include "common/errors.h"
#include "study_chart.h"
#include "study_report.h"

namespace bedlab::cli::study {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}


double err(const ConvergenceRow& r) { return r.r.K / r.r.K_ref - 1; }

// Rows of one (set, tau, phi) on the node-centred sphere, sorted by N.
using Key = std::tuple<std::string, double, double>;
std::map<Key, std::vector<const ConvergenceRow*>> node_series(const std::vector<ConvergenceRow>& rows) {
  std::map<Key, std::vector<const ConvergenceRow*>> m;
  for (const auto& r : rows)
    if (r.position == "node") m[{r.set, r.c.tau, r.c.phi}].push_back(&r);
  for (auto& [k, v] : m) {
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->r.N < b->r.N; });
    // one row per box size (a rerun of the same case replaces the earlier one)
    std::vector<const ConvergenceRow*> u;
    for (auto* p : v)
      if (!u.empty() && u.back()->r.L == p->r.L) u.back() = p;
      else u.push_back(p);
    v = u;
  }
  return m;
}

struct Fit {
  double p = 0, C = 0, n0 = 0, n1 = 0;  // order, constant, the N range fitted
  bool ok = false;
  bool converges = false;  // error falls toward 0 over the finest three sizes
};

// Order p over N >= n_min up to the first change of sign of the error (the monotone approach; past
// a crossing |error| is no power of N). converges: p > 0.5 and the error at the finest N at most
// (N_coarsest / N_finest)^0.5 times that at the coarsest N >= n_min (order >= 0.5 end to end).
Fit fit(const std::vector<const ConvergenceRow*>& v, double n_min) {
  std::vector<double> N, e;
  double first = 0, last = 0, N_first = 0, N_last = 0;
  bool crossed = false;
  for (auto* r : v) {
    if (r->r.N < n_min - 1e-9) continue;
    const double x = err(*r);
    if (N_first == 0) first = x, N_first = r->r.N;
    last = x, N_last = r->r.N;
    if (x * first < 0) crossed = true;
    if (!crossed) N.push_back(r->r.N), e.push_back(std::abs(x));
  }
  Fit f;
  f.ok = convergence_order(N, e, f.p, f.C);
  if (f.ok) f.n0 = N.front(), f.n1 = N.back();
  f.converges = (f.ok ? f.p > 0.5 : crossed) && N_last > N_first &&
                std::abs(last) <= std::sqrt(N_first / N_last) * std::abs(first);
  return f;
}

}  // namespace

std::string convergence_csv_header() {
  return "set,position,phi,N_wanted,tau,offset_x,offset_y,offset_z,L,N,K,K_zick_homsy,K_ratio,error_pct,steps,wall_s,"
         "cpu_s,steady,blew_up,balance";
}

std::string convergence_csv_line(const ConvergenceRow& w) {
  std::ostringstream s;
  s << '"' << w.set << "\"," << w.position << ',' << w.c.phi << ',' << w.c.N << ',' << w.c.tau << ','
    << fmt("%.4f", w.c.offset.x) << ',' << fmt("%.4f", w.c.offset.y) << ',' << fmt("%.4f", w.c.offset.z) << ','
    << w.r.L << ',' << fmt("%.4f", w.r.N) << ',' << fmt("%.6g", w.r.K) << ',' << w.r.K_ref << ','
    << fmt("%.5f", w.r.ratio()) << ',' << fmt("%.3f", 100 * (w.r.ratio() - 1)) << ',' << w.r.steps << ','
    << fmt("%.3f", w.r.wall_s) << ',' << fmt("%.3f", w.r.cpu_s) << ',' << (w.r.steady ? 1 : 0) << ','
    << (w.r.blew_up ? 1 : 0) << ',' << fmt("%.2e", w.r.balance);
  return s.str();
}

std::vector<ConvergenceRow> read_convergence_csv(const std::vector<std::string>& files) {
  std::vector<ConvergenceRow> rows;
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) throw InputError("--report", "cannot read " + f);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty() || line.rfind("set,", 0) == 0) continue;
      auto c = split_csv_line(line);
      if (c.size() < 20) throw InputError("--report", f + " line " + std::to_string(n) + ": expected 20 fields");
      ConvergenceRow r;
      try {
        r.set = c[0];
        r.position = c[1];
        r.c.phi = std::stod(c[2]);
        r.c.N = std::stod(c[3]);
        r.c.tau = std::stod(c[4]);
        r.c.offset = {std::stod(c[5]), std::stod(c[6]), std::stod(c[7])};
        r.r.L = std::stoi(c[8]);
        r.r.N = std::stod(c[9]);
        r.r.K = std::stod(c[10]);
        r.r.K_ref = std::stod(c[11]);
        r.r.steps = std::stoll(c[14]);
        r.r.wall_s = std::stod(c[15]);
        r.r.cpu_s = std::stod(c[16]);
        r.r.steady = c[17] == "1";
        r.r.blew_up = c[18] == "1";
        r.r.balance = std::stod(c[19]);
      } catch (const std::exception&) {
        throw InputError("--report", f + " line " + std::to_string(n) + ": not a number where one is expected");
      }
      rows.push_back(r);
    }
  }
  return rows;
}

bool convergence_order(const std::vector<double>& N, const std::vector<double>& err, double& p, double& C) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < N.size() && i < err.size(); ++i) {
    if (!(N[i] > 0 && err[i] > 0)) continue;
    const double x = std::log(N[i]), y = std::log(err[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  if (n < 2 || sxx * n - sx * sx <= 0) return false;
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  p = -slope;
  C = std::exp((sy - slope * sx) / n);
  return true;
}

void write_convergence_report(const std::vector<ConvergenceRow>& rows, const std::filesystem::path& dir,
                              const std::string& doc) {
  std::filesystem::create_directories(dir);
  const auto series = node_series(rows);
  std::set<double> taus, phis;
  std::vector<std::string> sets;
  for (const auto& [k, v] : series) {
    taus.insert(std::get<1>(k));
    phis.insert(std::get<2>(k));
    if (std::find(sets.begin(), sets.end(), std::get<0>(k)) == sets.end()) sets.push_back(std::get<0>(k));
  }
  std::ostringstream md;
  md << "K / K_ZH (Zick & Homsy 1982, simple-cubic array) of one fixed sphere in a periodic cube, centred on a "
        "lattice node, against the sphere diameter N in lattice cells. Order p: least-squares slope of "
        "log |K / K_ZH - 1| against log N over N >= 5, up to the first change of sign of the error "
        "(|error| ~ C N^-p; past a crossing the error is no power of N). *converges*: p > 0.5 (or a crossing) "
        "and |error| at the finest N at most (N_coarsest / N_finest)^0.5 times that at the coarsest (order >= 0.5 "
        "end to end); \"-\": one size only. CPU: one thread, the whole run to steady state.\n";
  struct Summary {
    std::string set;
    double tau, phi, p, n0, n1, finest_N, finest_err, wall;
    bool conv, ok, one;  // one: a single size, no verdict
  };
  std::vector<Summary> sum;
  for (double tau : taus)
    for (double phi : phis) {
      std::set<int> Ls;
      std::map<int, double> N_of_L;
      for (const auto& [k, v] : series)
        if (std::get<1>(k) == tau && std::get<2>(k) == phi)
          for (auto* r : v) Ls.insert(r->r.L), N_of_L[r->r.L] = r->r.N;
      if (Ls.empty()) continue;
      md << "\n### phi = " << phi << ", tau = " << tau << " (K_ZH = " << fmt("%.4g", zick_homsy_simple_cubic_K(phi)) << ")\n\n| set |";
      for (int L : Ls) md << " N " << fmt("%.2f", N_of_L[L]) << " |";
      md << " order p | converges | CPU s (finest) |\n|---|";
      for (std::size_t i = 0; i < Ls.size(); ++i) md << "---|";
      md << "---|---|---|\n";
      for (const auto& s : sets) {
        auto it = series.find({s, tau, phi});
        if (it == series.end()) continue;
        md << "| " << s << " |";
        for (int L : Ls) {
          const ConvergenceRow* hit = nullptr;
          for (auto* r : it->second)
            if (r->r.L == L) hit = r;
          md << " " << (hit ? fmt("%.4f", hit->r.ratio()) + (hit->r.steady ? "" : " (not steady)") : "") << " |";
        }
        const Fit f = fit(it->second, 5);
        const auto* last = it->second.back();
        const bool one = it->second.size() < 2;
        md << " " << (f.ok ? fmt("%.2f", f.p) : "-") << " | " << (one ? "-" : f.converges ? "yes" : "no") << " | "
           << fmt("%.3g", last->r.cpu_s) << " |\n";
        sum.push_back({s, tau, phi, f.p, f.n0, f.n1, last->r.N, err(*last), last->r.cpu_s, f.converges, f.ok, one});
      }
    }
  // Sphere position: node-centred, between nodes, random offsets.
  std::map<std::tuple<std::string, double, double, int>, std::vector<const ConvergenceRow*>> pos;
  for (const auto& r : rows) pos[{r.set, r.c.tau, r.c.phi, r.r.L}].push_back(&r);
  std::ostringstream pm;
  for (const auto& [k, v] : pos) {
    std::vector<double> rnd;
    double node = NAN, between = NAN;
    for (auto* r : v) {
      if (r->position == "random") rnd.push_back(r->r.ratio());
      if (r->position == "node") node = r->r.ratio();
      if (r->position == "between") between = r->r.ratio();
    }
    if (rnd.size() < 2) continue;
    double m = 0, s2 = 0;
    for (double x : rnd) m += x;
    m /= rnd.size();
    for (double x : rnd) s2 += (x - m) * (x - m);
    const double sd = std::sqrt(s2 / (rnd.size() - 1));
    const auto [mn, mx] = std::minmax_element(rnd.begin(), rnd.end());
    pm << "| " << std::get<0>(k) << " | " << std::get<2>(k) << " | " << std::get<1>(k) << " | "
       << fmt("%.2f", v.front()->r.N) << " | " << (std::isnan(node) ? "" : fmt("%.4f", node)) << " | "
       << (std::isnan(between) ? "" : fmt("%.4f", between)) << " | " << rnd.size() << " | " << fmt("%.4f", m)
       << " | " << fmt("%.4f", sd) << " | " << fmt("%.4f", *mn) << " - " << fmt("%.4f", *mx) << " |\n";
  }
  if (!pm.str().empty())
    md << "\n### Sphere position relative to the lattice\n\nK / K_ZH with the sphere centre on a node, midway "
          "between 8 nodes, and at random offsets (uniform in [0, 1/2]^3 cells from a node; mean, sample "
          "standard deviation, range).\n\n| set | phi | tau | N | node | between | random runs | mean | sd | range |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n"
       << pm.str();
  // Summary read off the rows: per tau and phi the converging set with the smallest |error| at N ~ 6
  // and N ~ 12, and the sets that do not converge.
  auto converging = [&](const std::string& set, double tau, double phi) {
    for (const auto& x : sum)
      if (x.set == set && x.tau == tau && x.phi == phi) return x.conv && !x.one;
    return false;
  };
  md << "\n### Summary\n\n";
  for (double tau : taus)
    for (double phi : phis)
      for (double want : {6.0, 12.0}) {
        const ConvergenceRow* best = nullptr;
        for (const auto& [k, v] : series)
          if (std::get<1>(k) == tau && std::get<2>(k) == phi && converging(std::get<0>(k), tau, phi))
            for (auto* r : v)
              if (std::abs(r->r.N / want - 1) < 0.12 && (!best || std::abs(err(*r)) < std::abs(err(*best)))) best = r;
        if (best)
          md << "- tau " << tau << ", phi " << phi << ", N " << fmt("%.2f", best->r.N) << ": smallest error of the converging sets "
             << fmt("%+.2f %%", 100 * err(*best)) << " with " << best->set << "\n";
      }
  {
    std::string no;
    for (const auto& x : sum)
      if (!x.conv && !x.one) no += (no.empty() ? "" : "; ") + x.set + " (tau " + fmt("%g", x.tau) + ", phi " + fmt("%g", x.phi) + ")";
    md << "- not converging by the rule above: " << (no.empty() ? "none" : no) << "\n";
  }
  md << "\n### Orders of convergence\n\n| set | tau | phi | order p | N fitted | error at finest N | finest N | converges |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : sum)
    md << "| " << s.set << " | " << s.tau << " | " << s.phi << " | " << (s.ok ? fmt("%.2f", s.p) : "-") << " | "
       << (s.ok ? fmt("%.1f", s.n0) + " - " + fmt("%.1f", s.n1) : "-") << " | "
       << fmt("%+.2f %%", 100 * s.finest_err) << " | " << fmt("%.2f", s.finest_N) << " | "
       << (s.one ? "-" : s.conv ? "yes" : "no")
       << " |\n";

  // Charts: |error| vs N per solid fraction (one series per option set, tau by line style), and
  // |error| vs wall time per solid fraction (points labelled with N).
  std::vector<std::string> charts;
  for (double phi : phis) {
    ChartSpec conv, cost;
    conv.title = "PSM drag K on a simple-cubic array (phi " + fmt("%g", phi) +
                 ") vs Zick & Homsy: error vs sphere diameter (labels: signed error %; dashed: tau 0.7)";
    conv.x_title = "sphere diameter [lattice cells]";
    conv.y_title = "|K / K_ZH - 1| [%]";
    cost.title = "PSM drag K on a simple-cubic array (phi " + fmt("%g", phi) +
                 ") vs Zick & Homsy: error vs CPU time (labels: cells per diameter)";
    cost.x_title = "CPU time to steady state, 1 thread [s]";
    cost.y_title = "|K / K_ZH - 1| [%]";
    int k = 0;
    for (const auto& s : sets) {
      int t = 0;
      for (double tau : taus) {
        auto it = series.find({s, tau, phi});
        // the sets swept over N at this phi (3 or more sizes at some tau); the tables have all
        bool swept = false;
        for (double tt : taus) {
          auto jt = series.find({s, tt, phi});
          swept = swept || (jt != series.end() && jt->second.size() >= 3);
        }
        if (it == series.end() || !swept) { ++t; continue; }
        ChartSeries a, b;
        a.name = b.name = s + ", tau " + fmt("%g", tau);
        a.rgb = b.rgb = chart_colour(k);
        a.marker = b.marker = chart_marker(k);
        a.dashed = b.dashed = t > 0;
        for (auto* r : it->second) {
          const double e = std::max(1e-3, 100 * std::abs(err(*r)));
          a.x.push_back(r->r.N), a.y.push_back(e), a.labels.push_back(fmt("%+.1f", 100 * err(*r)));
          b.x.push_back(std::max(1e-3, r->r.cpu_s)), b.y.push_back(e), b.labels.push_back(fmt("%.3g", r->r.N));
        }
        conv.series.push_back(a);
        cost.series.push_back(b);
        ++t;
      }
      ++k;
    }
    if (conv.series.empty()) continue;
    // reference slopes through the middle of the data: first and second order
    {
      double x0 = 1e300, x1 = 0, ymid = 0;
      int n = 0;
      for (const auto& se : conv.series)
        for (std::size_t i = 0; i < se.x.size(); ++i) x0 = std::min(x0, se.x[i]), x1 = std::max(x1, se.x[i]), ymid += std::log(se.y[i]), ++n;
      ymid = std::exp(ymid / n);
      for (int order : {1, 2}) {
        ChartSeries r;
        r.name = order == 1 ? "slope -1 (first order)" : "slope -2 (second order)";
        r.rgb = order == 1 ? std::array<unsigned char, 3>{170, 170, 170} : std::array<unsigned char, 3>{110, 110, 110};
        r.dashed = true;
        r.marker = 4;
        const double xm = std::sqrt(x0 * x1);
        r.x = {x0, x1};
        r.y = {ymid * std::pow(xm / x0, order), ymid * std::pow(xm / x1, order)};
        conv.series.push_back(r);
      }
    }
    const std::string tag = fmt("%.3f", phi).substr(2);
    if (write_chart(conv, dir / ("psm_convergence_phi" + tag + ".png"))) charts.push_back("psm_convergence_phi" + tag + ".png");
    if (write_chart(cost, dir / ("psm_cost_phi" + tag + ".png"))) charts.push_back("psm_cost_phi" + tag + ".png");
  }
  for (const auto& c : charts) md << "\n![" << c << "](" << c << ")\n";
  {
    std::ofstream f(dir / "convergence.md");
    if (!f) throw InputError("--out", "cannot write " + (dir / "convergence.md").string());
    f << "# PSM convergence on simple-cubic arrays\n\n" << md.str();
  }
  std::printf("wrote %s/convergence.md and %zu charts\n", dir.string().c_str(), charts.size());
  if (!doc.empty()) {
    std::filesystem::path d(doc);
    if (!d.parent_path().empty()) std::filesystem::create_directories(d.parent_path());
    for (const auto& c : charts)
      std::filesystem::copy_file(dir / c, d.parent_path() / c, std::filesystem::copy_options::overwrite_existing);
    std::ofstream f(d);
    if (!f) throw InputError("--doc", "cannot write " + d.string());
    f << "# PSM convergence on simple-cubic arrays\n\nGenerated by `bedlab-cli study convergence --report "
         "docs/accuracy/psm-convergence.csv --doc docs/accuracy/psm-convergence.md` from the rows that "
         "`bench/lbm/psm_convergence.sh` writes (code: `app/cli/study_psm*.cpp`); rerun it rather than editing.\n\n"
      << md.str();
    std::printf("wrote %s\n", d.string().c_str());
  }
}

}  // namespace bedlab::cli::study
