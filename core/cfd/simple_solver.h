// SIMPLE pressure-velocity coupling (Patankar 1980, sec. 6.7) for the volume-averaged,
// incompressible gas of CFD-DEM, model A of Anderson & Jackson (1967) in the form of
// Tsuji et al. (1993) / Zhou et al. (2010):
//
//   d(eps)/dt + div(eps u) = 0                                                   (continuity)
//   rho [d(eps u)/dt + div(eps u u)] = -eps grad p - (B u - S) + div(eps mu grad u)  (momentum)
//
// p is the pressure with the hydrostatic gas head removed (so no rho g term appears; the
// particles get the matching buoyancy -rho V_p g separately) and -(B u - S) is the drag of
// the particles on the gas, linearised per cell (B = sum w beta_p / V, S = sum w beta_p v_p / V,
// see coupling.h) and treated implicitly so stiff drag (rho eps / B ~ 1e-4 s) is stable.
// The viscous term is the simplified div(eps mu grad u) (the common CFD-DEM choice; it is
// negligible next to drag in a bed).
//
// Discretisation: staggered grid, implicit Euler in time, hybrid convection (Patankar eq. 5.64)
// in the non-conservative a_P = sum a_nb + a_P^0 form (Patankar eq. 5.62), which uses the
// discrete continuity with d(eps)/dt. Boundaries (seed paper): uniform inflow eps v = U at
// y = 0 (tangential velocity 0), p = 0 at the top face y = L (zero-gradient outflow),
// full slip on the four side walls (no normal flow, no shear), or with gas.cfd.wall = "no_slip"
// tangential velocity 0 on the wall face (shear mu eps u / (h/2), as the inlet's).
//
// Pressure correction: the p' system is symmetric positive definite (Dirichlet p' = 0 at the
// outlet face) with a pattern that never changes, so it is solved with Eigen's SimplicialLDLT:
// the symbolic analysis (fill-reducing ordering) is done once, each SIMPLE iteration only
// re-factorises numerically. For the CFD-DEM grids (10^2..10^4 cells) a direct solve costs
// less than a Krylov solve converged to round-off, and an exact p' makes every cell conserve
// mass to machine precision after each correction.
#pragma once
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <array>
#include <vector>

#include "cfd/cfd_params.h"
#include "cfd/gas_state.h"

namespace bedlab::cfd {

struct SimpleReport {
  int iterations = 0;
  bool converged = false;
  double residual_predicted = 0;  // last iteration: max relative imbalance of the momentum-predicted velocities
  double residual_corrected = 0;  // after the last correction (machine precision when the p' solve is exact)
};

class SimpleSolver {
 public:
  SimpleSolver(const Grid& g, double rho, double mu, const SimpleSettings& settings);

  // Advance the gas one implicit step dt: s.eps (new level), s.eps_old, s.drag_* and
  // s.inlet_superficial_m_per_s are inputs; s.vel, s.p are the initial guess and the result.
  SimpleReport step(GasState& s, double dt);

  // Per-cell continuity residual in kg/s: rho (eps - eps_old) V / dt + net outflow.
  void mass_imbalance(const GasState& s, double dt, std::vector<double>& r) const;
  // Reference mass flow through one horizontal cell face: rho A_y max(|U|, 1e-3 m/s).
  double flux_scale(const GasState& s) const;
  // Superficial velocity eps_f u_f through face f of axis a (inlet U, walls 0).
  static double face_flux(const GasState& s, int a, int f);
  // True where the face velocity is an unknown (not the inlet, not a wall).
  bool solved(int a, int f) const { return solved_[a][f] != 0; }

 private:
  struct Row {
    std::array<int, 6> nb{};
    std::array<double, 6> a{};
    double ap = 1, b = 0;
  };
  // Which cells a face lies between (-1: none) and what it is; built once per grid.
  enum class FaceKind : char { interior, inlet, wall, outlet };
  struct FaceCells {
    int lo = -1, hi = -1;
    FaceKind kind = FaceKind::interior;
  };
  // The momentum CV of a solved face and its six links (-a, +a, -b, +b, -c, +c), from the grid
  // and the wall setting alone: built once, so assembly does only the arithmetic.
  enum class Link : char {
    none,        // full-slip wall: no flux, no shear
    axis_lo,     // along a, to the face below (cell L's centre)
    axis_hi,     // along a, to the face above (cell R's centre)
    axis_out,    // along a, above an outlet face: zero-gradient outflow
    tan_inlet,   // across, at the inlet: tangential velocity 0 half a cell away
    tan_outlet,  // across, at the outlet: zero gradient
    tan_wall,    // across, at a no-slip wall
    tan_inner    // across, to the neighbouring face of the same axis
  };
  struct LinkAt {
    Link kind = Link::none;
    bool nb_solved = false;        // the neighbour face is an unknown (else a fixed value)
    int nbf = -1;                  // neighbour face (axis a)
    int flux_l = -1, flux_r = -1;  // across: the b-faces of cells L and R on that side
    int cell_l = -1, cell_r = -1;  // tan_inner: the cells beside L and R across it
  };
  struct MomentumCv {
    int f = -1, cL = -1, cR = -1;
    bool outlet = false;
    std::array<LinkAt, 6> link;
  };
  void build_momentum_cvs();
  // eps_f u_f of face f (the arithmetic of superficial_face_velocity, without the index maths).
  double flux_of(const GasState& s, int a, int f) const;
  void fill_flux(const GasState& s);  // flux_ for every face
  void assemble_momentum(int a, const GasState& s, double dt);
  void sweep_momentum(int a, GasState& s) const;
  void correct_pressure(GasState& s, const std::vector<double>& r);
  void build_pressure_pattern();

  Grid g_;
  double rho_, mu_;
  SimpleSettings set_;
  std::array<std::vector<Row>, 3> rows_;
  std::array<std::vector<MomentumCv>, 3> cvs_;  // the solved faces of each axis, in face order
  std::array<std::vector<char>, 3> solved_;
  std::array<std::vector<double>, 3> d_;  // d = eps_f A / a_P (Patankar eq. 6.25)
  std::array<std::vector<double>, 3> flux_;  // superficial face velocity of the present iterate
  std::array<std::vector<FaceCells>, 3> fc_;
  // The p' matrix: its fixed pattern, and for each solved face the positions in m_'s value
  // array of its (L,L), (R,R), (L,R), (R,L) entries (outlet faces: (L,L) only).
  Eigen::SparseMatrix<double> m_;
  std::vector<int> diag_pos_;
  std::array<std::vector<std::array<int, 4>>, 3> face_pos_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::VectorXd rhs_, pc_;
  std::vector<double> r_;  // continuity residual of the present iterate
};

}  // namespace bedlab::cfd
