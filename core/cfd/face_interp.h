// Trilinear interpolation of staggered face fields (velocity, pressure gradient) to a point.
// Component a is sampled at x_a = m h_a (faces) along its own axis and at cell centres
// (l + 1/2) h_b along the other two; beyond the outermost centres the value is held constant
// (zero gradient, matching the full-slip walls and the zero-gradient outflow).
#pragma once
#include <array>
#include <vector>

#include "cfd/gas_state.h"
#include "common/vec3.h"

namespace bedlab::cfd {

// Value of face field `field` (normal axis a) at point x.
double interpolate_face(const Grid& g, int a, const std::vector<double>& field, const Vec3& x);
// All three components.
Vec3 interpolate_faces(const Grid& g, const std::array<std::vector<double>, 3>& field, const Vec3& x);

// The pressure gradient on the faces: (p_R - p_L)/h inside; 0 on the slip walls; at the inlet
// the first interior value (p linear there, as in the pressure-drop extrapolation); at the
// outlet (0 - p_top)/(h/2) (p = 0 on the outlet face).
void pressure_gradient(const GasState& s, std::array<std::vector<double>, 3>& grad);

// Cell-centred velocity (mean of the two faces of each component).
Vec3 cell_velocity(const GasState& s, int cell);

}  // namespace bedlab::cfd
