// Momentum equations of the SIMPLE solver: assembly of one velocity component on its
// staggered control volumes and Gauss-Seidel sweeps. See simple_solver.h for the equations.
#include <algorithm>

#include "cfd/face_interp.h"

#include "cfd/simple_solver.h"

namespace bedlab::cfd {

namespace {
enum class Nb { none, fixed, same, solved };  // how a neighbour value enters the equation
}

void SimpleSolver::build_momentum_cvs() {
  const Grid& g = g_;
  for (int a = 0; a < 3; ++a) {
    const int na = g.n[a];
    cvs_[a].clear();
    for (int f = 0; f < g.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      const auto q = g.face_coords(a, f);
      const int m = q[a];
      MomentumCv cv;
      cv.f = f;
      cv.outlet = (a == 1 && m == na);
      auto qL = q;
      qL[a] = m - 1;
      const auto qR = cv.outlet ? qL : q;  // the ghost above the outlet mirrors the top cell
      cv.cL = g.cell(qL);
      cv.cR = g.cell(qR);
      for (int d = 0; d < 6; ++d) {
        const int b = d / 2, sg = (d % 2) ? 1 : -1;
        LinkAt& l = cv.link[d];
        if (b == a) {
          if (sg < 0 || !cv.outlet) {
            auto qn = q;
            qn[a] = m + sg;
            l.nbf = g.face(a, qn);
            l.kind = sg < 0 ? Link::axis_lo : Link::axis_hi;
          } else {
            l.kind = Link::axis_out;
          }
        } else {
          const int qb = q[b] + sg;
          auto fL = qL, fR = qR;
          fL[b] = fR[b] = q[b] + (sg > 0 ? 1 : 0);
          l.flux_l = g.face(b, fL);
          l.flux_r = g.face(b, fR);
          if (qb < 0 || qb >= g.n[b]) {
            if (b == 1) l.kind = qb < 0 ? Link::tan_inlet : Link::tan_outlet;
            else l.kind = set_.no_slip_walls ? Link::tan_wall : Link::none;
          } else {
            auto qn = q;
            qn[b] = qb;
            l.nbf = g.face(a, qn);
            auto qLn = qL, qRn = qR;
            qLn[b] = qRn[b] = qb;
            l.cell_l = g.cell(qLn);
            l.cell_r = g.cell(qRn);
            l.kind = Link::tan_inner;
          }
        }
        l.nb_solved = l.nbf >= 0 && solved_[a][l.nbf];
      }
      cvs_[a].push_back(cv);
    }
  }
}

void SimpleSolver::assemble_momentum(int a, const GasState& s, double dt) {
  const Grid& g = g_;
  const double V = g.volume(), Aa = g.area(a), ha = g.h[a];
  auto& rows = rows_[a];
  const std::vector<double>& u = s.vel[a];
  fill_flux(s);  // eps_f u_f of the present iterate, every face
  for (const MomentumCv& cv : cvs_[a]) {
    const int f = cv.f, cL = cv.cL, cR = cv.cR;
    const bool outlet = cv.outlet;
    const double epsL = s.eps[cL], epsR = s.eps[cR];
    const double eps_f = outlet ? epsL : 0.5 * (epsL + epsR);
    const double eps_f_old = outlet ? s.eps_old[cL] : 0.5 * (s.eps_old[cL] + s.eps_old[cR]);
    Row r;
    double sum_a = 0;
    for (int d = 0; d < 6; ++d) {
      const int b = d / 2, sg = (d % 2) ? 1 : -1;
      const LinkAt& l = cv.link[d];
      double F = 0, D = 0, value = 0;  // mass flux in +b through this CV face; conductance
      Nb kind = Nb::none;
      switch (l.kind) {
        // CV face at the centre of cell L (below) or R (above): flux from the mean of its two faces.
        case Link::axis_lo:
          F = rho_ * epsL * 0.5 * (u[l.nbf] + u[f]) * Aa;
          D = mu_ * epsL * Aa / ha;
          break;
        case Link::axis_hi:
          F = rho_ * epsR * 0.5 * (u[f] + u[l.nbf]) * Aa;
          D = mu_ * epsR * Aa / ha;
          break;
        case Link::axis_out:
          F = rho_ * epsL * u[f] * Aa;  // zero-gradient outflow, no diffusion
          kind = Nb::same;
          break;
        default: {
          // CV face normal to b at the edge between rows q[b] and q[b] + sg: the mean of the mass
          // fluxes of cells L and R through their b-faces on that side (so the CV conserves mass).
          const double Ab = g.area(b), hb = g.h[b];
          const double flL = flux_[b][l.flux_l], flR = flux_[b][l.flux_r];
          F = rho_ * Ab * (outlet ? flL : 0.5 * (flL + flR));
          switch (l.kind) {
            case Link::tan_inlet:  // tangential gas velocity 0 half a cell away
              D = mu_ * eps_f * Ab / (0.5 * hb);
              kind = Nb::fixed;
              break;
            case Link::tan_outlet: kind = Nb::same; break;  // zero gradient
            case Link::tan_wall:  // no-slip wall: no flux, tangential velocity 0 on the face
              F = 0;
              D = mu_ * eps_f * Ab / (0.5 * hb);
              kind = Nb::fixed;
              break;
            case Link::tan_inner: {
              const double e4 = 0.25 * (epsL + epsR + s.eps[l.cell_l] + s.eps[l.cell_r]);
              D = mu_ * e4 * Ab / hb;
              break;
            }
            default: F = D = 0;  // full slip wall: no flux, no shear
          }
        }
      }
      if (l.nbf >= 0) {
        kind = l.nb_solved ? Nb::solved : Nb::fixed;
        if (kind == Nb::fixed) value = u[l.nbf];
      }
      const double Fout = sg * F;
      const double coef = std::max({-Fout, D - 0.5 * Fout, 0.0});  // hybrid scheme
      r.nb[d] = -1;
      r.a[d] = 0;
      if (kind == Nb::fixed) {
        sum_a += coef;
        r.b += coef * value;
      } else if (kind == Nb::solved) {
        r.nb[d] = l.nbf;
        r.a[d] = coef;
        sum_a += coef;
      }  // Nb::same: a_nb (phi_nb - phi_P) = 0, dropped from both sides; Nb::none: no link
    }
    const double ap0 = rho_ * eps_f_old * V / dt;
    // Drag of the CV integrated per half cell with the superficial velocity eps_f u_f continuous
    // across the face (interstitial eps_f u_f / eps in each half), so that a jump of eps (the
    // bed surface) keeps each half's pressure drop: -eps_f dp/dy = B_f u_f - S_f with
    //   B_f = eps_f^2 / 2 (B_L / eps_L^2 + B_R / eps_R^2),  S_f = eps_f / 2 (S_L / eps_L + S_R / eps_R)
    // (both reduce to B, S where eps is uniform).
    double B, S;
    if (outlet) {
      B = s.drag_coef[cL];
      S = s.drag_src[a][cL];
    } else {
      B = 0.5 * eps_f * eps_f * (s.drag_coef[cL] / (epsL * epsL) + s.drag_coef[cR] / (epsR * epsR));
      S = 0.5 * eps_f * (s.drag_src[a][cL] / epsL + s.drag_src[a][cR] / epsR);
    }
    const double pL = s.p[cL], pR = outlet ? -pL : s.p[cR];  // outlet ghost: p = 0 on the face
    const double ap = sum_a + ap0 + B * V;
    r.b += ap0 * s.vel_old[a][f] + eps_f * (pL - pR) * Aa + S * V;
    const double alpha = set_.velocity_relaxation;  // Patankar eq. 4.61
    r.ap = ap / alpha;
    r.b += (1 - alpha) * r.ap * s.vel[a][f];
    d_[a][f] = eps_f * Aa / r.ap;
    rows[f] = r;
  }
}

void SimpleSolver::sweep_momentum(int a, GasState& s) const {
  auto& u = s.vel[a];
  const auto& rows = rows_[a];
  for (int it = 0; it < set_.momentum_sweeps; ++it)
    for (int f = 0; f < g_.faces(a); ++f) {
      if (!solved_[a][f]) continue;
      const Row& r = rows[f];
      double sum = r.b;
      for (int d = 0; d < 6; ++d)
        if (r.nb[d] >= 0) sum += r.a[d] * u[r.nb[d]];
      u[f] = sum / r.ap;
    }
}

}  // namespace bedlab::cfd
