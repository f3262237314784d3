// The void fraction a particle's drag sees, averaged over a box centred on the particle.
//
// With "cell_shares" the drag law and the interstitial gas velocity of particle i use
// eps_i = sum_k w_k eps_cell(k) over the particle's own cells: the average over fixed cells of
// ~3 d. A packed slab of the bed with a gas gap thinner than a cell (a horizontal crack) then
// sees the cell's mean of slab and gap, i.e. far less drag than a packed layer has, and that
// drag depends on where the slab sits relative to the cell faces. This pins the slabs: above
// U_mf a narrow bed splits into motionless slabs with gaps pinned to the grid (docs/cfd-dem.md).
//
// "centred_box" (default) averages the solid volume over a box of one cell's edges centred on
// the particle (shifted inward at a wall, so it always holds a full cell volume): the same
// averaging volume as the cell, but moving with the particle, so the drag no longer depends on
// the particle's position relative to the grid. The gas equations still use the cell void
// fraction (mass conservation), and the gas-side drag B, S is summed from the same beta_p, so
// the momentum exchange stays exact.
//
// Method: the solid volume is deposited on a fine grid of bins (about d/2) with the per-axis
// spherical-segment shares (void_fraction.h), summed into a 3-D prefix table; the solid volume
// in any axis-aligned box is then exact for that piecewise-constant density, from the eight
// corner values of the trilinearly interpolated prefix table. O(particles + bins) per fluid step.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cfd/grid.h"
#include "model/particles.h"

namespace bedlab::cfd {

enum class ParticleVoidFraction { cell_shares, centred_box };
ParticleVoidFraction particle_void_fraction_from_name(const std::string& name);  // "cell_shares" | "centred_box"

class BoxVoidFraction {
 public:
  // Bins of edge ~bin_m (at least one per axis) over the grid's box; averaging box = one cell.
  void setup(const Grid& g, double bin_m);
  // eps of every particle (1 for particles whose centre is outside the box), clamped to [eps_min, 1].
  void compute(const Particles& p, double eps_min, std::vector<double>& eps);

 private:
  double prefix(double x, double y, double z) const;  // solid volume in [0,x] x [0,y] x [0,z]
  Grid g_;
  std::array<int, 3> nb_{1, 1, 1};
  std::array<double, 3> hb_{1, 1, 1};
  std::vector<double> bins_, table_;
};

}  // namespace bedlab::cfd
