// `bedlab-cli study convergence`: PSM drag on simple-cubic arrays against Zick & Homsy for one
// option set over lists of solid fraction, cells per diameter, tau and sphere position
// (study_psm.h); one CSV row per run. `--report CSV...` turns collected rows into the tables,
// orders of convergence and charts (study_psm_report.cpp).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "args.h"
#include "common/errors.h"
#include "study_psm.h"
#include "study_psm_report.h"

namespace bedlab::cli::study {
namespace {

const char* kHelp =
    "usage: bedlab-cli study convergence [options]          (runs; one CSV row per run)\n"
    "       bedlab-cli study convergence --report CSV [CSV...] --out DIR [--doc FILE]\n"
    "One fixed sphere in a periodic cube (simple-cubic array), body-force driven Stokes flow, K against\n"
    "Zick & Homsy (1982), run to steady state, in lattice units.\n"
    "  --phi LIST             solid fractions (default 0.125,0.216,0.45), each in [0.01, 0.5236]\n"
    "  --n LIST               cells per diameter wanted (default 4,8,16), each in [2, 64]; the box is\n"
    "                         the nearest whole number of cells, the sphere fits the fraction exactly\n"
    "  --tau LIST             relaxation times (default 0.52), each in (0.5, 2]\n"
    "  --collision bgk|trt    (default bgk)   --trt-magic X   TRT Lambda in [0.001, 1] (default 3/16)\n"
    "  --solid-term noble_torczynski|owen_sc2|owen_sc3 (default noble_torczynski)\n"
    "  --solid-fraction closed_form|sampling (default closed_form)   --sampling-depth K in [2, 16] (4)\n"
    "  --position node|between|random   sphere centre on a node, midway between 8 nodes, or random\n"
    "                         offsets (--offsets K of them, --seed S); default node\n"
    "  --tol X                stopping rule: predicted remaining change of K below X K (default 1e-4)\n"
    "  --csv FILE             append the rows here (default: stdout only)\n"
    "  --report ...           read rows of earlier runs; write DIR/convergence.md and charts\n";

std::string fmt_g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::vector<double> number_list(const Args& a, const std::string& flag, const std::string& def, double lo, double hi) {
  std::vector<double> v;
  std::stringstream ss(a.value(flag).value_or(def));
  std::string item;
  while (std::getline(ss, item, ',')) {
    double x = 0;
    try {
      std::size_t used = 0;
      x = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(flag, "\"" + item + "\" is not a number");
    }
    if (!(x >= lo && x <= hi))
      throw InputError(flag, item + " is outside [" + fmt_g(lo) + ", " + fmt_g(hi) + "]");
    v.push_back(x);
  }
  if (v.empty()) throw InputError(flag, "expects a comma-separated list of numbers");
  return v;
}

std::string choice(const Args& a, const std::string& flag, const std::vector<std::string>& allowed) {
  const std::string v = a.value(flag).value_or(allowed[0]);
  for (const auto& x : allowed)
    if (v == x) return v;
  std::string all;
  for (const auto& x : allowed) all += (all.empty() ? "" : ", ") + x;
  throw InputError(flag, "\"" + v + "\" is not one of " + all);
}

}  // namespace

int cmd_study_convergence(const std::vector<std::string>& argv) {
  Args a(argv,
         {"--phi", "--n", "--tau", "--collision", "--trt-magic", "--solid-term", "--solid-fraction", "--sampling-depth",
          "--position", "--offsets", "--seed", "--tol", "--csv", "--report", "--out", "--doc"},
         {"--help"});
  if (a.has("--help")) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (a.has("--report")) {
    std::vector<std::string> files = a.values("--report");
    for (std::size_t i = 1; i < a.positional().size(); ++i) files.push_back(a.positional()[i]);
    const std::filesystem::path out = a.value("--out").value_or("out/convergence");
    write_convergence_report(read_convergence_csv(files), out, a.value("--doc").value_or(""));
    return kExitOk;
  }
  if (a.positional().size() != 1) throw InputError("study convergence", std::string("unexpected argument\n") + kHelp);
  PsmSet set;
  set.collision = choice(a, "--collision", {"bgk", "trt"}) == "trt" ? lbm::Collision::TRT : lbm::Collision::BGK;
  set.trt_magic = a.number("--trt-magic", 3.0 / 16, 0.001, 1);
  const std::string term = choice(a, "--solid-term", {"noble_torczynski", "owen_sc2", "owen_sc3"});
  set.term = term == "owen_sc2" ? lbm::SolidTerm::OwenSC2 : term == "owen_sc3" ? lbm::SolidTerm::OwenSC3
                                                                               : lbm::SolidTerm::NobleTorczynski;
  set.fraction = choice(a, "--solid-fraction", {"closed_form", "sampling"}) == "sampling" ? lbm::FractionMethod::Sampling
                                                                                           : lbm::FractionMethod::ClosedForm;
  set.sampling_depth = int(a.integer("--sampling-depth", 4, 2, 16));
  const auto phis = number_list(a, "--phi", "0.125,0.216,0.45", 0.01, 0.5236);
  const auto ns = number_list(a, "--n", "4,8,16", 2, 64);
  const auto taus = number_list(a, "--tau", "0.52", 0.5 + 1e-6, 2);
  const std::string pos = choice(a, "--position", {"node", "between", "random"});
  const int n_off = pos == "random" ? int(a.integer("--offsets", 4, 1, 100)) : 1;
  std::mt19937 rng(static_cast<unsigned>(a.integer("--seed", 1, 0, 1LL << 31)));
  std::uniform_real_distribution<double> uni(0, 0.5);
  std::vector<Vec3> offsets;
  for (int k = 0; k < n_off; ++k)
    offsets.push_back(pos == "node" ? Vec3{0, 0, 0} : pos == "between" ? Vec3{0.5, 0.5, 0.5} : Vec3{uni(rng), uni(rng), uni(rng)});
  const double tol = a.number("--tol", 1e-4, 1e-8, 0.1);
  std::ofstream csv;
  if (auto f = a.value("--csv")) {
    const bool fresh = !std::filesystem::exists(*f) || std::filesystem::file_size(*f) == 0;
    csv.open(*f, std::ios::app);
    if (!csv) throw InputError("--csv", "cannot write " + *f);
    if (fresh) csv << convergence_csv_header() << '\n';
  }
  std::printf("%s\n", convergence_csv_header().c_str());
  for (double tau : taus)
    for (double phi : phis)
      for (double n : ns)
        for (std::size_t k = 0; k < offsets.size(); ++k) {
          ArrayCase c;
          c.phi = phi;
          c.N = n;
          c.tau = tau;
          c.set = set;
          c.offset = offsets[k];
          c.tol = tol;
          ConvergenceRow row{set.label(), pos, c, run_array(c)};
          const std::string line = convergence_csv_line(row);
          std::printf("%s\n", line.c_str());
          std::fflush(stdout);
          if (csv) csv << line << '\n' << std::flush;
        }
  return kExitOk;
}

}  // namespace bedlab::cli::study
