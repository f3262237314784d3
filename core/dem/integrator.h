// Velocity-Verlet integration of translation and (optionally) rotation.
#pragma once
#include "common/vec3.h"
#include "model/particles.h"

namespace bedlab::dem {

// v += F/m dt/2 ; x += v dt   (and omega += T/I dt/2 when rotation is on)
void kick_drift(Particles& p, double dt, bool rotation);
// v += F/m dt/2               (and omega += T/I dt/2)
void kick(Particles& p, double dt, bool rotation);
void zero_forces(Particles& p);

}  // namespace bedlab::dem
