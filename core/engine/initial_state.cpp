#include "engine/initial_state.h"

#include <cmath>

#include "common/errors.h"
#include "engine/bubble_metric.h"
#include "dem/bed_metrics.h"
#include "dem/packing.h"
#include "io/hdf5_snapshots.h"
#include "lbm/convection.h"

namespace bedlab {

void load_initial_particles(const Scene& scene, Particles& p) {
  if (scene.packing.kind != "hdf5") {
    dem::build_packing(scene, p);
    return;
  }
  // A saved packing: the last snapshot of a bedlab run (e.g. paper-table1-settle's output).
  SnapshotReader reader(scene.packing.file);
  if (reader.count() == 0) throw InputError("packing.file", "\"" + scene.packing.file + "\" holds no snapshot");
  p = reader.particles(reader.count() - 1, scene.particles.density_kg_per_m3);
  if (static_cast<long long>(p.size()) != scene.particles.count)
    throw InputError("particles.count", "= " + std::to_string(scene.particles.count) + " but packing.file \"" +
                                            scene.packing.file + "\" holds " + std::to_string(p.size()) +
                                            " particles; set particles.count to match");
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      if (p.pos[i][c] - p.radius[i] < -0.5 * p.radius[i] || p.pos[i][c] + p.radius[i] > scene.box_m[c] + 0.5 * p.radius[i])
        throw InputError("packing.file", "particle id " + std::to_string(p.id[i]) + " of \"" + scene.packing.file +
                                             "\" lies outside this scene's domain.size_m");
    p.vel[i] = p.omega[i] = Vec3{};  // a saved packing starts at rest
  }
}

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
  dem::BedMetrics bed = dem::bed_metrics(p, scene.box_m);
  d["bed_height_m"] = bed.bed_height_m;
  d["bed_void_fraction"] = bed.bed_void_fraction;
  d["bed_top_centre_m"] = bed.top_centre_m;
  // Void layers spanning the thickness under the bed surface (engine/bubble_metric.h).
  BubbleMetric bub = bubble_metric(p, scene.box_m, scene.particles.diameter_m, bed.bed_height_m);
  d["bubble_present"] = bub.present ? 1.0 : 0.0;
  d["bubble_area_fraction"] = bub.area_fraction;
  if (scene.gas.model != "none") {
    // Bubbles vs convection (the seed's Figure 3): v_y in the centre third of the thickness (z)
    // against the front/rear thirds, particles within the bed only. Instantaneous here; the
    // summary's time average over the window gives the convection index of the run.
    lbm::ConvectionProfile c(scene.box_m.z, 3, 0.0, bed.bed_height_m);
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
