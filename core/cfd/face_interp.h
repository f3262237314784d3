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

// The face fields `field[a]` (normal axis a) at point x, each component from its own faces.
Vec3 interpolate_faces(const Grid& g, const std::array<std::vector<double>, 3>& field, const Vec3& x);

// Superficial velocity eps_f u_f on every face (inlet U, walls 0): continuous across a jump of
// eps (the bed surface), unlike the interstitial velocity, so this is the field interpolated
// to the particles (interstitial u = interpolated eps u / eps_particle).
void superficial_velocity(const GasState& s, std::array<std::vector<double>, 3>& flux);
double superficial_face_velocity(const GasState& s, int a, int f);

// Pressure on face f of axis a from the half-cell momentum balances of its cells (drag
// coefficient B, particle source S, superficial flux of the face): inside, the mean of
// p_L - drop_L and p_R + drop_R; inlet (y = 0): p_0 + drop of the bottom half-cell at the inlet
// flux U (the bottom half-cell has no momentum CV of its own, so a linear extrapolation would
// miss its drag where the gas turns sideways or the particles move). Slip walls: the cell
// pressure (zero normal gradient); outlet: 0.
double face_pressure(const GasState& s, int a, int f);
// Cell pressure gradient (p(upper face) - p(lower face)) / h per axis, Pa/m.
void cell_pressure_gradient(const GasState& s, std::vector<Vec3>& grad);

// Cell-centred velocity (mean of the two faces of each component).
Vec3 cell_velocity(const GasState& s, int cell);

}  // namespace bedlab::cfd
