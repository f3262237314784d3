// SI <-> lattice units for the LBM, in one place.
//   dx = d / N                       (N = gas.lbm.cells_per_diameter, d = nominal particle diameter)
//   dt: the lattice velocity u_lat = U_max dt / dx must stay <= gas.lbm.max_lattice_velocity (a Mach
//       limit, Ma = u_lat / c_s, c_s = 1/sqrt(3)); dt is a whole number k of DEM steps:
//       k = gas.lbm.coupling_interval, or (0 = auto) the largest k with k dt_DEM <= dt_Mach.
//   nu_lat = nu dt / dx^2,  tau = 1/2 + 3 nu_lat
//   rho0 = 1: force F_SI = F_lat rho dx^4 / dt^2, torque T_SI = T_lat rho dx^5 / dt^2,
//   velocity u_SI = u_lat dx / dt, pressure p_SI = rho (dx/dt)^2 drho / 3.
// Stable ranges (refused with InputError otherwise):
//   tau - 1/2 >= 0.01 (BGK; 0.05 with a Zou-He inlet and outlet) / 0.002 (TRT, Lambda = 3/16);
//   0 < u_lat <= 0.3; and the grid Reynolds
//   number Re_g = u_lat / nu_lat <= 10 (BGK) / 25 (TRT). The Re_g limits are measured: an impulsively
//   started Zou-He channel (12 x 24 x 12, inlet U = u_lat / 3) blew up at Re_g = 15 (BGK, tau - 1/2 = 0.02)
//   and 60 (TRT, 0.005) but stayed bounded at Re_g = 10 (BGK, 0.03) and 30 (TRT, 0.01) (tests/lbm).
#pragma once
#include "lbm/collide.h"

namespace bedlab::lbm {

constexpr double kMinTauExcessBgk = 0.01;
// BGK with the Zou-He inlet and outlet: the frozen FCC column of tests/lbm (eps 0.427, N = 6.5,
// U = 0.05 m/s) diverged from the inlet layers at tau - 1/2 = 0.0285, 0.034 and 0.040 (after 570,
// 700 and 920 steps) and stayed bounded at 0.0485 (1500 steps) and 0.057 (6000); TRT stayed
// bounded down to 0.0029.
constexpr double kMinTauExcessBgkOpen = 0.05;
constexpr double kMinTauExcessTrt = 0.002;
constexpr double kMaxLatticeVelocityAllowed = 0.3;
constexpr double kMaxGridReynoldsBgk = 10;
constexpr double kMaxGridReynoldsTrt = 25;
// Runtime guard on the gas's peak speed (LbmEffect, every kGasSpeedCheckSteps LBM steps): the run
// stops with a NumericalError once any node's lattice speed passes kMaxGasLatticeSpeed (Ma = 0.69,
// He-Luo's compressibility error ~ Ma^2 is then ~50 %) or its grid Reynolds number u/nu_lat passes
// the value at which the impulsive channel above blew up (BGK 15, TRT 60). Pores and wall gaps carry
// gas several times the expected maximum the step was sized for, so the design limits above do not
// bound the peak.
constexpr double kMaxGasLatticeSpeed = 0.4;
constexpr double kDivergentGridReynoldsBgk = 15;
constexpr double kDivergentGridReynoldsTrt = 60;
constexpr int kGasSpeedCheckSteps = 32;

struct UnitInputs {
  double diameter_m = 0.9e-3;
  double cells_per_diameter = 6;
  double viscosity_Pa_s = 1.8e-5;
  double density_kg_per_m3 = 1.14;
  double expected_max_velocity_m_per_s = 1.0;
  double max_lattice_velocity = 0.1;
  double dem_dt_s = 1e-6;
  int coupling_interval = 0;  // 0 = auto
  Collision collision = Collision::BGK;
  bool open_column = false;  // Zou-He inlet and outlet on y (sets the BGK tau limit)
};

struct Units {
  double dx_m = 0, dt_s = 0, tau = 1, nu_lattice = 0, rho_kg_per_m3 = 1;
  double lattice_velocity_max = 0;  // U_max dt / dx
  int dem_steps_per_lbm_step = 1;
  double velocity_to_si() const { return dx_m / dt_s; }
  double force_to_si() const { return rho_kg_per_m3 * dx_m * dx_m * dx_m * dx_m / (dt_s * dt_s); }
  double torque_to_si() const { return force_to_si() * dx_m; }
  double pressure_to_si(double drho) const { return rho_kg_per_m3 * velocity_to_si() * velocity_to_si() * drho / 3; }
  double mach() const { return lattice_velocity_max * 1.7320508075688772; }
  double grid_reynolds() const { return lattice_velocity_max / nu_lattice; }
};

// Largest LBM step the Mach limit allows (s).
double mach_limited_dt_s(const UnitInputs& in);
// Derives the units; throws InputError naming the gas.lbm field to change, with the range.
Units derive_units(const UnitInputs& in);

}  // namespace bedlab::lbm
