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
    for (int f = 0; f < g.faces(a); ++f) {
      int m = g.face_coords(a, f)[a];
      // Walls (x, z) and the inlet (y = 0) are fixed; the outlet face y = L is an unknown.
      solved_[a][f] = (m >= 1 && (m < g.n[a] || a == 1)) ? 1 : 0;
    }
  }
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
      const double flow = A * face_flux(s, a, f);
      if (flow == 0.0) continue;
      auto q = g_.face_coords(a, f);
      const int m = q[a];
      if (m < g_.n[a]) r[g_.cell(q)] -= flow;  // inflow into the cell above
      if (m > 0) {
        q[a] = m - 1;
        r[g_.cell(q)] += flow;  // outflow from the cell below
      }
    }
  }
}

void SimpleSolver::correct_pressure(GasState& s, const std::vector<double>& r) {
  const int nc = g_.cells();
  trip_.clear();
  for (int c = 0; c < nc; ++c) trip_.emplace_back(c, c, 0.0);  // keeps the pattern fixed
  for (int a = 0; a < 3; ++a) {
    const double A = rho_ * g_.area(a);
    for (int f = 0; f < g_.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      auto q = g_.face_coords(a, f);
      const int m = q[a];
      const double c = A * s.face_eps(a, f) * d_[a][f];
      auto ql = q;
      ql[a] = m - 1;
      const int L = g_.cell(ql);
      if (m == g_.n[a]) {  // outlet: u' = 2 d p'_L (ghost p' = -p'_L puts p' = 0 on the face)
        trip_.emplace_back(L, L, 2 * c);
        continue;
      }
      const int R = g_.cell(q);
      trip_.emplace_back(L, L, c);
      trip_.emplace_back(R, R, c);
      trip_.emplace_back(L, R, -c);
      trip_.emplace_back(R, L, -c);
    }
  }
  m_.resize(nc, nc);
  m_.setFromTriplets(trip_.begin(), trip_.end());
  if (!analysed_) {
    ldlt_.analyzePattern(m_);
    analysed_ = true;
  }
  ldlt_.factorize(m_);
  if (ldlt_.info() != Eigen::Success) throw NumericalError("gas:cfd: pressure-correction factorisation failed");
  Eigen::VectorXd rhs(nc);
  for (int c = 0; c < nc; ++c) rhs[c] = -r[c];
  Eigen::VectorXd pc = ldlt_.solve(rhs);
  for (int a = 0; a < 3; ++a)
    for (int f = 0; f < g_.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      auto q = g_.face_coords(a, f);
      const int m = q[a];
      auto ql = q;
      ql[a] = m - 1;
      const double pl = pc[g_.cell(ql)];
      const double pr = (m == g_.n[a]) ? -pl : pc[g_.cell(q)];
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
  std::vector<double> r;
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
