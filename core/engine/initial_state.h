// The run's initial particles: a generated packing or a saved HDF5 packing.
#pragma once
#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab {

void load_initial_particles(const Scene& scene, Particles& p);

}  // namespace bedlab
