// The particle-derived figures every frame carries, whatever the gas model (the diagnostics keys,
// SI units in the name):
//   kinetic_energy_J, rotational_energy_J     translational + rotational (I = m d^2 / 10), rotational
//   mean_vertical_velocity_m_per_s            mass-weighted mean v_y
//   bed_height_m, bed_void_fraction, bed_top_centre_m           metrics/bed_metrics.h
//   bubble_present, bubble_area_fraction                        metrics/bubble_metric.h
//   convection_centre_vy_m_per_s, convection_walls_vy_m_per_s,
//   convection_index_m_per_s (with a gas model, particles within the bed)  metrics/convection.h
#pragma once
#include <map>
#include <string>

#include "model/particles.h"
#include "scene/scene.h"

namespace bedlab {

std::map<std::string, double> particle_diagnostics(const Scene& scene, const Particles& p);

}  // namespace bedlab
