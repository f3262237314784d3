// Gidaspow (1994, "Multiphase Flow and Fluidization", eqs. 5.63-5.66): Ergun (1952) for dense
// regions and Wen & Yu (1966) for dilute ones, as inter-phase coefficient beta (kg/m^3/s) with
// drag per volume beta (u - v) (model A, like Beetstra's F_d):
//   eps <= 0.8: beta = 150 phi^2 mu / (eps d^2) + 1.75 phi rho |u - v| / d            (Ergun)
//   eps >  0.8: beta = 3/4 C_D eps phi rho |u - v| / d * eps^-2.65                     (Wen & Yu)
//               C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above; Re = eps rho |u-v| d / mu.
// Per particle beta_p = beta V_p / phi:
//   Ergun:   beta_p = V_p [150 phi mu / (eps d^2) + 1.75 rho |u - v| / d]
//   Wen-Yu:  beta_p = V_p 3/4 (C_D Re) mu eps^-2.65 / d^2   (C_D Re finite at Re = 0)
// In a uniform bed n F_d / eps is then exactly the Ergun pressure gradient
// 150 mu phi^2 U / (eps^3 d^2) + 1.75 phi rho U^2 / (eps^3 d) with U = eps |u - v|.
// The switch at eps = 0.8 is discontinuous (a known property of this law).
#pragma once
#include "cfd/drag_law.h"

namespace bedlab::cfd {

class GidaspowDrag : public DragLaw {
 public:
  std::string name() const override { return "gidaspow"; }
  double coefficient(const DragInput& in) const override;
};

}  // namespace bedlab::cfd
