// Di Felice (1994), Int. J. Multiphase Flow 20:153: the single-sphere drag at the superficial
// slip velocity times a voidage function,
//   F_total = 1/2 C_D rho (pi d^2 / 4) eps^2 |u - v| (u - v) eps^-chi,
//   C_D = (0.63 + 4.8 / sqrt(Re))^2 (Dallavalle),   Re = rho eps |u - v| d / mu,
//   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
// Di Felice's force balances the buoyant weight of a fluidised particle, i.e. it is the total
// fluid force; the model-A drag part is F_d = eps F_total (Zhou et al. 2010, Table 2), so
//   beta_p = (pi d mu / 8) (0.63 sqrt(Re) + 4.8)^2 eps^(2 - chi)   (finite at Re = 0).
#pragma once
#include "cfd/drag_law.h"

namespace bedlab::cfd {

class DiFeliceDrag : public DragLaw {
 public:
  std::string name() const override { return "difelice"; }
  double coefficient(const DragInput& in) const override;
};

}  // namespace bedlab::cfd
