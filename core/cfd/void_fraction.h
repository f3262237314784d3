// Void fraction of the gas cells from the particles.
//
// Two mappings of a particle's volume onto the cells:
//  - "centre":  all of it goes to the cell holding the particle centre (Tsuji et al. 1993).
//  - "divided" (default): the volume is divided over the cells the sphere overlaps. Per axis the
//    exact fraction of a sphere's volume on each side of a cell plane is the spherical-segment
//    formula f(s) = (1 + t)^2 (2 - t) / 4, t = s / r (fraction below the plane at offset s from
//    the centre); the 3-D share of a cell is the product of the three 1-D shares. The product
//    is exact when the sphere crosses planes of one axis only and conserves each particle's
//    volume exactly in every case (the shares sum to 1); at an edge or corner it spreads the
//    volume slightly differently from the exact lens volume. It removes the jumps of the centre
//    mapping when a particle crosses a cell face, which otherwise show as drag and pressure noise.
// Volume outside the box (a particle overlapping a wall) stays in the boundary cell. Particles
// whose centre is outside the box are not coupled to the gas (empty share).
//
// The cell void fraction is eps = 1 - V_solid / V_cell clamped to [eps_min, 1]. The default
// eps_min = 0.3 lies below random close packing (eps ~ 0.36) so a real packed cell is never
// clamped, but above what mapping artefacts produce (a centre-mapped cell can report eps << 0.3
// or even < 0 when many centres fall into it), where the drag laws (~ (1-eps)/eps^3) and the
// -eps grad p term lose meaning and the pressure equation becomes badly conditioned.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cfd/grid.h"
#include "model/particles.h"

namespace bedlab::cfd {

enum class Mapping { centre, divided };
Mapping mapping_from_name(const std::string& name);  // "centre" | "divided"

// The cells a particle is spread over (at most 2 per axis: cells are at least one diameter).
struct CellShare {
  int n = 0;
  std::array<int, 8> cell{};
  std::array<double, 8> w{};  // sums to 1 when n > 0
};

// Fraction of a sphere's volume with coordinate offset below s from its centre (radius r).
double sphere_fraction_below(double s, double r);

void map_particles(const Grid& g, Mapping mapping, const Particles& p, std::vector<CellShare>& shares);
// Solid volume per cell (m^3) from the shares.
void solid_volume(const Grid& g, const Particles& p, const std::vector<CellShare>& shares, std::vector<double>& vs);
// eps = clamp(1 - vs / V_cell, eps_min, 1); returns how many cells were clamped at eps_min.
int void_fraction(const Grid& g, const std::vector<double>& vs, double eps_min, std::vector<double>& eps);

}  // namespace bedlab::cfd
