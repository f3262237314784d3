// The void fraction a particle's drag law sees.
//
// "cell_shares": eps_i = sum_k w_k eps_cell(k) over the particle's own cells, an average over
// fixed cells of ~3 d. A packed slab of the bed with a gas gap thinner than a cell (a horizontal
// crack) then sees the cell's mean of slab and gap, far less drag than a packed layer has, and
// all particles of the cell see the same value whether they sit at the gap or inside the slab.
// Above U_mf a narrow bed (16 d x 6 d, 5 x 2 cells) then splits into motionless slabs whose
// gaps are pinned to the cell faces (kinetic energy ~1e-22 J; docs/models/cfd-dem.md).
//
// "centred_box" (default): the smaller of eps_i above and the void fraction of a box of one
// cell's edges centred on the particle (shifted inward at a wall, so it always spans a full cell
// volume). Both are averages over a cell-sized volume that contains the particle; empty space
// (a gap, the freeboard) in the volume only dilutes them, so the denser one is the better
// estimate of the packing the particle sits in. The box moves with the particle: particles at
// a gap see less solid than those inside the slab, and a slab's drag no longer drops because a
// cell face cuts it. Where the packing is uniform on the cell scale both agree (a bed whose
// surface lies on a cell face keeps the cell value for its top layer). Only the drag law's eps
// argument changes: the gas equations keep the cell void fraction (mass conservation), the
// interstitial gas velocity at the particle keeps eps_i above, and the gas-side drag B, S is
// summed from the same beta_p, so the momentum exchange is unchanged in form.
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

enum class ParticleVoidFraction { cell_shares, centred_box, paired_box };
// "cell_shares" | "centred_box" | "paired_box"
ParticleVoidFraction particle_void_fraction_from_name(const std::string& name);

class BoxVoidFraction {
 public:
  // Bins of edge ~bin_m (at least one per axis) over the grid's box; averaging box = one cell.
  void setup(const Grid& g, double bin_m);
  // eps of every particle (1 for particles whose centre is outside the box), clamped to [eps_min, 1].
  // exclude_self: leave each particle's own volume out of its box ("paired_box").
  void compute(const Particles& p, double eps_min, std::vector<double>& eps, bool exclude_self = false);

 private:
  // A coordinate along axis a in the table: its bin i and the fraction t across it.
  struct At {
    int i;
    double t;
  };
  At at(int a, double x) const;
  double prefix(const At& x, const At& y, const At& z) const;  // solid volume in [0,x] x [0,y] x [0,z]
  Grid g_;
  std::array<int, 3> nb_{1, 1, 1};
  std::array<double, 3> hb_{1, 1, 1};
  std::vector<double> bins_, table_;
};

}  // namespace bedlab::cfd
