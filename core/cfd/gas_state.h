// The state of the CFD-DEM gas on its staggered grid (all SI).
#pragma once
#include <array>
#include <vector>

#include "cfd/grid.h"

namespace bedlab::cfd {

struct GasState {
  Grid grid;
  std::array<std::vector<double>, 3> vel;      // interstitial gas velocity on faces, m/s
  std::array<std::vector<double>, 3> vel_old;  // at the previous fluid time level
  std::vector<double> p;                       // cell pressure relative to the outlet, hydrostatic gas head removed, Pa
  std::vector<double> eps, eps_old;            // cell void fraction now / at the previous fluid time level
  // Linearised particle drag per cell (model A source -(B u - S) in the gas momentum):
  std::vector<double> drag_coef;                  // B = sum_p w beta_p / V_cell, kg/(m^3 s)
  std::array<std::vector<double>, 3> drag_src;    // S = sum_p w beta_p v_p / V_cell, N/m^3
  double inlet_superficial_m_per_s = 0;        // U at the bottom face

  void resize(const Grid& g) {
    grid = g;
    for (int a = 0; a < 3; ++a) {
      vel[a].assign(g.faces(a), 0.0);
      vel_old[a].assign(g.faces(a), 0.0);
      drag_src[a].assign(g.cells(), 0.0);
    }
    p.assign(g.cells(), 0.0);
    eps.assign(g.cells(), 1.0);
    eps_old.assign(g.cells(), 1.0);
    drag_coef.assign(g.cells(), 0.0);
  }
  // Void fraction on face f of axis a (mean of the two cells; a boundary face takes its one cell).
  double face_eps(int a, int f, bool old = false) const {
    const auto& e = old ? eps_old : eps;
    auto q = grid.face_coords(a, f);
    int m = q[a];
    auto lo = q, hi = q;
    lo[a] = m - 1;
    if (m == 0) return e[grid.cell(hi)];
    if (m == grid.n[a]) return e[grid.cell(lo)];
    return 0.5 * (e[grid.cell(lo)] + e[grid.cell(hi)]);
  }
};

}  // namespace bedlab::cfd
