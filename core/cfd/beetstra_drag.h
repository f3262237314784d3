// Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53:489, eq. (11): the drag of a random
// monodisperse array of spheres from lattice-Boltzmann simulations, normalised by the Stokes
// drag of a sphere at the superficial slip velocity,
//   F_d = 3 pi mu d eps (u - v) F(phi, Re),   phi = 1 - eps,   Re = rho eps |u - v| d / mu,
//   F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//     + 0.413 Re / (24 eps^2) * [1/eps + 3 phi eps + 8.4 Re^-0.343] / [1 + 10^(3 phi) Re^-(1 + 4 phi)/2].
// F excludes the share of the mean pressure gradient (total force F_d / eps in a uniform bed).
//
// Optional polydisperse correction (van der Hoef et al. 2005, J. Fluid Mech. 528:233, used by
// Beetstra et al. 2007 for their bidisperse arrays): F_i = F(phi, <Re>) g(y_i),
//   g(y) = [eps y + phi y^2 + 0.064 eps y^3] / (1 + 0.064 eps),   y_i = d_i / <d>,
// with <d> the Sauter mean diameter and <Re> on <d>. Our division by (1 + 0.064 eps) makes g(1)
// exactly 1 so the monodisperse limit is the law above.
#pragma once
#include "cfd/drag_law.h"

namespace bedlab::cfd {

class BeetstraDrag : public DragLaw {
 public:
  explicit BeetstraDrag(bool polydisperse = false) : poly_(polydisperse) {}
  std::string name() const override { return "beetstra"; }
  double coefficient(const DragInput& in) const override;
  // The normalised drag F(phi, Re) of eq. (11) (common/correlations.h), eps clamped to [1e-6, 1].
  static double normalised(double eps, double re);
  // The size correction g(y) above.
  static double size_factor(double eps, double y);

 private:
  bool poly_;
};

}  // namespace bedlab::cfd
