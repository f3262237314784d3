// The PSM convergence rows of `bedlab-cli study accuracy` (model "LBM PSM"): K against Zick &
// Homsy on simple-cubic arrays (study_psm.h) at the bed's tau 0.52 against cells per diameter, for
// the shipped gas.lbm defaults, the set the convergence study picks and the alternatives it compared
// (docs/accuracy/psm-convergence.md has the whole study).
#include <cstdio>

#include "study_psm.h"
#include "study_types.h"

namespace bedlab::cli::study {

std::vector<Point> run_psm(const Options& o) {
  std::vector<Point> out;
  // Tags in parentheses after the set's label; "(study pick) (defaults)" when the defaults are the pick.
  std::vector<std::pair<std::string, PsmSet>> sets;
  if (study_pick().label() == default_psm_set().label()) {
    sets.push_back({"(study pick) (defaults)", study_pick()});
  } else {
    sets.push_back({"(defaults)", default_psm_set()});
    sets.push_back({"(study pick)", study_pick()});
  }
  if (!o.quick) {
    PsmSet nt;  // Noble & Torczynski's original: BGK, NT, closed-form fractions
    PsmSet paper;
    paper.collision = lbm::Collision::TRT;
    paper.trt_magic = 0.01;
    paper.term = lbm::SolidTerm::OwenSC3;
    paper.fraction = lbm::FractionMethod::Sampling;
    for (const PsmSet& s : {nt, paper}) {
      bool have = false;
      for (const auto& x : sets) have = have || x.second.label() == s.label();
      if (!have) sets.push_back({"", s});
    }
  }
  const std::vector<double> phis = o.quick ? std::vector<double>{0.216, 0.45} : std::vector<double>{0.125, 0.216, 0.45};
  const std::vector<double> Ns = o.quick ? std::vector<double>{4, 8} : std::vector<double>{4, 6, 8, 12};
  const double tau = 0.52;
  for (const auto& [tag, set] : sets)
    for (double phi : phis)
      for (double N : Ns) {
        if (phi < 0.2 && N > 8) continue;  // the dilute array needs ~N^5 CPU: its finer points are in the study
        ArrayCase c;
        c.phi = phi;
        c.N = N;
        c.tau = tau;
        c.set = set;
        c.tol = 1e-3;
        const ArrayResult r = run_array(c);
        char setting[16], knob[160], note[128], problem[64];
        std::snprintf(setting, sizeof setting, "%.3g", r.N);
        std::snprintf(knob, sizeof knob, "phi %g: %s%s%s", phi, set.label().c_str(), tag.empty() ? "" : " ",
                      tag.c_str());
        std::snprintf(problem, sizeof problem, "periodic SC array, phi %g, tau %g", phi, tau);
        std::snprintf(note, sizeof note, "%d^3 nodes, %lld LBM steps, %s, CPU %.3g s", r.L, r.steps,
                      r.steady ? "steady" : "NOT steady", r.cpu_s);
        Point p{"LBM PSM", problem, knob, setting, r.N, "drag K vs Zick & Homsy", r.K, r.K_ref};
        p.wall_s = r.wall_s;
        p.steps = r.steps;
        p.note = note;
        finish_point(p, o, out);
      }
  return out;
}

}  // namespace bedlab::cli::study
