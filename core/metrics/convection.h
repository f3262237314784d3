// Convection metric of a thin bed (the seed's Figure 3: particles rise in the centre of the
// smallest dimension and fall next to the front/rear walls).
//
// Definition: the box thickness [0, L_z] is cut into `bins` equal slabs along z (default 3:
// rear [0, L/3), centre [L/3, 2L/3), front [2L/3, L]); only particles with y in [y_lo, y_hi]
// count (the bed; default all). The profile value of a slab is the time average of the particle
// vertical velocity v_y over every sample and every particle in the slab:
//   <v_y>_b = sum_samples sum_{i in b} v_y,i / sum_samples N_b      (m/s; particle-weighted)
// convection_index = <v_y>_centre - (<v_y>_rear + <v_y>_front) / 2 for three slabs: positive
// when the centre rises relative to the walls (the seed's LBM-DEM pattern).
#pragma once
#include <vector>

#include "model/particles.h"

namespace bedlab {

class ConvectionProfile {
 public:
  ConvectionProfile(double thickness_m, int bins = 3, double y_lo_m = -1e300, double y_hi_m = 1e300);
  void add(const Particles& p);  // one sample: the local particles [0, n_local)
  int bins() const { return int(sum_.size()); }
  long long samples() const { return samples_; }
  double mean_vy(int bin) const;     // NaN if the bin never held a particle
  long long count(int bin) const { return count_[bin]; }
  double centre_vy() const;          // three bins: the middle one
  double walls_vy() const;           // three bins: mean of the outer two
  double convection_index() const;   // centre_vy() - walls_vy()

 private:
  double L_, ylo_, yhi_;
  std::vector<double> sum_;
  std::vector<long long> count_;
  long long samples_ = 0;
};

}  // namespace bedlab
