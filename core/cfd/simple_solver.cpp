#include "cfd/simple_solver.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cfd/face_interp.h"
#include "common/errors.h"

namespace bedlab::cfd {

SimpleSolver::SimpleSolver(const Grid& g, double rho, double mu, const SimpleSettings& settings)
    : g_(g), rho_(rho), mu_(mu), set_(settings) {
  for (int a = 0; a < 3; ++a) {
    rows_[a].assign(g.faces(a), Row{});
    solved_[a].assign(g.faces(a), 0);
    d_[a].assign(g.faces(a), 0.0);
    fc_[a].assign(g.faces(a), FaceCells{});
    for (int f = 0; f < g.faces(a); ++f) {
      auto q = g.face_coords(a, f);
      const int m = q[a];
      // Walls (x, z) and the inlet (y = 0) are fixed; the outlet face y = L is an unknown.
      solved_[a][f] = (m >= 1 && (m < g.n[a] || a == 1)) ? 1 : 0;
      FaceCells& c = fc_[a][f];
      if (m < g.n[a]) c.hi = g.cell(q);
      if (m > 0) {
        q[a] = m - 1;
        c.lo = g.cell(q);
      }
      if (a == 1) c.kind = m == 0 ? FaceKind::inlet : m == g.n[a] ? FaceKind::outlet : FaceKind::interior;
      else c.kind = (m == 0 || m == g.n[a]) ? FaceKind::wall : FaceKind::interior;
    }
  }
  build_pressure_pattern();
  build_momentum_cvs();
}

double SimpleSolver::flux_of(const GasState& s, int a, int f) const {
  const FaceCells& c = fc_[a][f];
  switch (c.kind) {
    case FaceKind::inlet: return s.inlet_superficial_m_per_s;
    case FaceKind::wall: return 0.0;
    case FaceKind::outlet: return s.eps[c.lo] * s.vel[a][f];
    default: return 0.5 * (s.eps[c.lo] + s.eps[c.hi]) * s.vel[a][f];
  }
}

void SimpleSolver::fill_flux(const GasState& s) {
  for (int a = 0; a < 3; ++a) {
    flux_[a].resize(g_.faces(a));
    for (int f = 0; f < g_.faces(a); ++f) flux_[a][f] = flux_of(s, a, f);
  }
}

// The p' pattern (diagonal, and the two cells of every interior solved face), built once; the
// value positions of each face's entries are looked up here so each iteration only adds numbers.
void SimpleSolver::build_pressure_pattern() {
  const int nc = g_.cells();
  std::vector<Eigen::Triplet<double>> trip;
  for (int c = 0; c < nc; ++c) trip.emplace_back(c, c, 1.0);
  for (int a = 0; a < 3; ++a)
    for (int f = 0; f < g_.faces(a); ++f)
      if (solved_[a][f] && fc_[a][f].kind == FaceKind::interior) {
        trip.emplace_back(fc_[a][f].lo, fc_[a][f].hi, 1.0);
        trip.emplace_back(fc_[a][f].hi, fc_[a][f].lo, 1.0);
      }
  m_.resize(nc, nc);
  m_.setFromTriplets(trip.begin(), trip.end());
  m_.makeCompressed();
  auto pos = [&](int row, int col) {
    for (int k = m_.outerIndexPtr()[col]; k < m_.outerIndexPtr()[col + 1]; ++k)
      if (m_.innerIndexPtr()[k] == row) return k;
    throw NumericalError("gas:cfd: pressure-correction pattern is missing an entry");
  };
  diag_pos_.resize(nc);
  for (int c = 0; c < nc; ++c) diag_pos_[c] = pos(c, c);
  for (int a = 0; a < 3; ++a) {
    face_pos_[a].assign(g_.faces(a), {-1, -1, -1, -1});
    for (int f = 0; f < g_.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      const FaceCells& c = fc_[a][f];
      if (c.kind == FaceKind::outlet) {
        face_pos_[a][f] = {diag_pos_[c.lo], -1, -1, -1};
        continue;
      }
      face_pos_[a][f] = {diag_pos_[c.lo], diag_pos_[c.hi], pos(c.lo, c.hi), pos(c.hi, c.lo)};
    }
  }
  ldlt_.analyzePattern(m_);
  rhs_.resize(nc);
  pc_.resize(nc);
}

double SimpleSolver::face_flux(const GasState& s, int a, int f) { return superficial_face_velocity(s, a, f); }

double SimpleSolver::flux_scale(const GasState& s) const {
  return rho_ * g_.area(1) * std::max(std::abs(s.inlet_superficial_m_per_s), 1e-3);
}

void SimpleSolver::mass_imbalance(const GasState& s, double dt, std::vector<double>& r) const {
  const double V = g_.volume();
  r.assign(g_.cells(), 0.0);
  for (int c = 0; c < g_.cells(); ++c) r[c] = rho_ * (s.eps[c] - s.eps_old[c]) * V / dt;
  for (int a = 0; a < 3; ++a) {
    const double A = rho_ * g_.area(a);
    for (int f = 0; f < g_.faces(a); ++f) {
      const double flow = A * flux_of(s, a, f);
      if (flow == 0.0) continue;
      const FaceCells& c = fc_[a][f];
      if (c.hi >= 0) r[c.hi] -= flow;  // inflow into the cell above
      if (c.lo >= 0) r[c.lo] += flow;  // outflow from the cell below
    }
  }
}

void SimpleSolver::correct_pressure(GasState& s, const std::vector<double>& r) {
  const int nc = g_.cells();
  double* val = m_.valuePtr();
  for (int k = 0; k < m_.nonZeros(); ++k) val[k] = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double A = rho_ * g_.area(a);
    for (int f = 0; f < g_.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      const FaceCells& fc = fc_[a][f];
      const double eps_f = fc.kind == FaceKind::outlet ? s.eps[fc.lo] : 0.5 * (s.eps[fc.lo] + s.eps[fc.hi]);
      const double c = A * eps_f * d_[a][f];
      const auto& at = face_pos_[a][f];
      if (at[1] < 0) {  // outlet: u' = 2 d p'_L (ghost p' = -p'_L puts p' = 0 on the face)
        val[at[0]] += 2 * c;
        continue;
      }
      val[at[0]] += c;
      val[at[1]] += c;
      val[at[2]] -= c;
      val[at[3]] -= c;
    }
  }
  ldlt_.factorize(m_);
  if (ldlt_.info() != Eigen::Success) throw NumericalError("gas:cfd: pressure-correction factorisation failed");
  for (int c = 0; c < nc; ++c) rhs_[c] = -r[c];
  pc_ = ldlt_.solve(rhs_);
  const Eigen::VectorXd& pc = pc_;
  for (int a = 0; a < 3; ++a)
    for (int f = 0; f < g_.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      const FaceCells& fc = fc_[a][f];
      const double pl = pc[fc.lo];
      const double pr = (fc.kind == FaceKind::outlet) ? -pl : pc[fc.hi];
      s.vel[a][f] += d_[a][f] * (pl - pr);  // Patankar eq. 6.24 (full correction)
    }
  for (int c = 0; c < nc; ++c) s.p[c] += set_.pressure_relaxation * pc[c];  // Patankar eq. 6.33
}

SimpleReport SimpleSolver::step(GasState& s, double dt) {
  SimpleReport rep;
  for (int a = 0; a < 3; ++a) s.vel_old[a] = s.vel[a];
  // Inlet faces: interstitial v = U / eps of the bottom cell, so eps v = U exactly.
  for (int f = 0; f < g_.faces(1); ++f) {
    auto q = g_.face_coords(1, f);
    if (q[1] == 0) s.vel[1][f] = s.inlet_superficial_m_per_s / s.eps[g_.cell(q)];
  }
  std::vector<double>& r = r_;
  const double scale = flux_scale(s);
  for (int it = 1; it <= set_.max_iterations; ++it) {
    for (int a = 0; a < 3; ++a) {
      assemble_momentum(a, s, dt);
      sweep_momentum(a, s);
    }
    mass_imbalance(s, dt, r);
    double worst = 0;
    for (double x : r) worst = std::max(worst, std::abs(x));
    rep.iterations = it;
    rep.residual_predicted = worst / scale;
    correct_pressure(s, r);
    if (!std::isfinite(rep.residual_predicted)) break;
    if (rep.residual_predicted < set_.tolerance) {
      rep.converged = true;
      break;
    }
  }
  mass_imbalance(s, dt, r);
  double worst = 0;
  for (double x : r) worst = std::max(worst, std::abs(x));
  rep.residual_corrected = worst / scale;
  if (!std::isfinite(rep.residual_corrected) || !std::isfinite(rep.residual_predicted)) {
    std::ostringstream m;
    m << "gas:cfd: SIMPLE produced a non-finite gas velocity or pressure after " << rep.iterations
      << " iterations (inlet U = " << s.inlet_superficial_m_per_s << " m/s, fluid dt = " << dt << " s)";
    throw NumericalError(m.str());
  }
  return rep;
}

}  // namespace bedlab::cfd
