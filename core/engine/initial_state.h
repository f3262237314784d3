// The run's initial particles: a generated packing or a saved HDF5 packing.
#pragma once
#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab {

// A random fill and a saved packing (whose order is the random fill's) are put in spatial
// order when the DEM runs them on several threads (at least dem::kMinParallel particles):
// cells of one diameter, the longest axis across gravity slowest, ids kept. The threads then
// own particles that are neighbours in the arrays too (dem/contact_effect.h, fused step).
// A lattice is generated layer by layer and keeps its order.
void load_initial_particles(const Scene& scene, Particles& p);

}  // namespace bedlab
