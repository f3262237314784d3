#include "engine/initial_state.h"

#include "common/errors.h"
#include "dem/packing.h"
#include "io/hdf5_snapshots.h"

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

}  // namespace bedlab
