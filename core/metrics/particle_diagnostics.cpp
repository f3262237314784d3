#include "metrics/particle_diagnostics.h"

#include <cmath>

#include "metrics/bed_metrics.h"
#include "metrics/bubble_metric.h"
#include "metrics/convection.h"

namespace bedlab {

std::map<std::string, double> particle_diagnostics(const Scene& scene, const Particles& p) {
  std::map<std::string, double> d;
  double ke_t = 0, ke_r = 0, vy = 0, mass = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    ke_t += 0.5 * p.mass[i] * dot(p.vel[i], p.vel[i]);
    double inertia = 0.1 * p.mass[i] * 4 * p.radius[i] * p.radius[i];
    ke_r += 0.5 * inertia * dot(p.omega[i], p.omega[i]);
    vy += p.mass[i] * p.vel[i].y;
    mass += p.mass[i];
  }
  d["kinetic_energy_J"] = ke_t + ke_r;
  d["rotational_energy_J"] = ke_r;
  d["mean_vertical_velocity_m_per_s"] = mass > 0 ? vy / mass : 0;
  BedMetrics bed = bed_metrics(p, scene.box_m);
  d["bed_height_m"] = bed.bed_height_m;
  d["bed_void_fraction"] = bed.bed_void_fraction;
  d["bed_top_centre_m"] = bed.top_centre_m;
  // Void layers spanning the thickness under the bed surface (bubble_metric.h).
  BubbleMetric bub = bubble_metric(p, scene.box_m, scene.particles.diameter_m, bed.bed_height_m);
  d["bubble_present"] = bub.present ? 1.0 : 0.0;
  d["bubble_area_fraction"] = bub.area_fraction;
  if (scene.gas.model != GasModel::None) {
    // Bubbles vs convection (the seed's Figure 3): v_y in the centre third of the thickness (z)
    // against the front/rear thirds, particles within the bed only. Instantaneous here; the
    // summary's time average over the window gives the convection index of the run.
    ConvectionProfile c(scene.box_m.z, 3, 0.0, bed.bed_height_m);
    c.add(p);
    if (std::isfinite(c.convection_index())) {
      d["convection_centre_vy_m_per_s"] = c.centre_vy();
      d["convection_walls_vy_m_per_s"] = c.walls_vy();
      d["convection_index_m_per_s"] = c.convection_index();
    }
  }
  return d;
}

}  // namespace bedlab
