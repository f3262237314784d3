// Key figures of a (settled) bed for summary.json: bed_height_m, bed_void_fraction.
//
// Bed height H: the box floor (y = 0) to the bed surface, where the surface is the mean over
// columns of the highest particle top (y_i + r_i) in each column. Columns tile the x-z
// cross-section with a side of about 2 mean diameters (at least 1 column per axis); empty
// columns are skipped. This is the height one reads off the top layer of a picture.
// Void fraction: eps = 1 - sum V_i / (A H), A = L_x L_z, V_i = pi d_i^3 / 6 over all particles.
#pragma once
#include "common/vec3.h"
#include "model/particles.h"

namespace bedlab {

struct BedMetrics {
  double bed_height_m = 0;
  double bed_void_fraction = 0;
  double top_centre_m = 0;          // max particle-centre height (the peers' "ytop")
  double particle_volume_m3 = 0;
};

BedMetrics bed_metrics(const Particles& p, const Vec3& box);

}  // namespace bedlab
