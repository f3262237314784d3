// The run's initial particles (generated packing or a saved HDF5 packing) and the
// particle-derived figures every frame carries (bed height, void fraction, energies).
#pragma once
#include <map>
#include <string>

#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab {

void load_initial_particles(const Scene& scene, Particles& p);
std::map<std::string, double> particle_diagnostics(const Scene& scene, const Particles& p);

}  // namespace bedlab
