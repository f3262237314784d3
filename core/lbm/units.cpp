// Lattice units and their stability checks (formulas in units.h).
#include "lbm/units.h"

#include <cmath>
#include <string>

#include "common/errors.h"
#include "scene/fields.h"

namespace bedlab::lbm {

double mach_limited_dt_s(const UnitInputs& in) {
  const double dx = in.diameter_m / in.cells_per_diameter;
  return in.max_lattice_velocity * dx / in.expected_max_velocity_m_per_s;
}

Units derive_units(const UnitInputs& in) {
  if (!(in.max_lattice_velocity > 0 && in.max_lattice_velocity <= kMaxLatticeVelocityAllowed))
    throw InputError("gas.lbm.max_lattice_velocity", "= " + format_number(in.max_lattice_velocity) +
                                                         " is outside the allowed range (0, 0.3]");
  Units u;
  u.rho_kg_per_m3 = in.density_kg_per_m3;
  u.dx_m = in.diameter_m / in.cells_per_diameter;
  const double dt_mach = mach_limited_dt_s(in);
  int k = in.coupling_interval;
  if (k <= 0) {
    k = int(std::floor(dt_mach / in.dem_dt_s * (1 + 1e-12)));
    if (k < 1)
      throw InputError("gas.lbm.max_lattice_velocity",
                       "the DEM step " + format_number(in.dem_dt_s) + " s exceeds the Mach-limited LBM step " +
                           format_number(dt_mach) + " s (u_lat <= " + format_number(in.max_lattice_velocity) +
                           " at U_max = " + format_number(in.expected_max_velocity_m_per_s) +
                           " m/s); lower run.dt_s or raise max_lattice_velocity (allowed (0, 0.3])");
  }
  u.dem_steps_per_lbm_step = k;
  u.dt_s = k * in.dem_dt_s;
  u.lattice_velocity_max = in.expected_max_velocity_m_per_s * u.dt_s / u.dx_m;
  if (u.lattice_velocity_max > in.max_lattice_velocity * (1 + 1e-9))
    throw InputError("gas.lbm.coupling_interval",
                     "= " + std::to_string(k) + " DEM steps gives a lattice velocity " +
                         format_number(u.lattice_velocity_max) + " above max_lattice_velocity " +
                         format_number(in.max_lattice_velocity) + "; use at most " +
                         std::to_string(int(std::floor(dt_mach / in.dem_dt_s))) + " (or 0 = auto)");
  u.nu_lattice = in.viscosity_Pa_s / in.density_kg_per_m3 * u.dt_s / (u.dx_m * u.dx_m);
  u.tau = 0.5 + 3 * u.nu_lattice;
  const double lim = in.collision == Collision::BGK ? (in.open_column ? kMinTauExcessBgkOpen : kMinTauExcessBgk)
                                                   : kMinTauExcessTrt;
  const double ex = u.tau - 0.5;
  if (ex < lim) {
    // tau - 1/2 grows like N (auto dt ~ dx) or N^2 (fixed dt): the N that reaches the limit.
    const double p = in.coupling_interval > 0 ? 0.5 : 1.0;
    const double n_min = in.cells_per_diameter * std::pow(lim / ex, p);
    throw InputError("gas.lbm.cells_per_diameter",
                     "= " + format_number(in.cells_per_diameter) + " gives tau - 1/2 = " + format_number(ex) +
                         ", below the stable limit " + format_number(lim) + " for collision \"" +
                         (in.collision == Collision::BGK ? "bgk" : "trt") + "\"" +
                         (in.collision == Collision::BGK && in.open_column ? " with a Zou-He inlet and outlet" : "") +
                         "; use cells_per_diameter >= " + format_number(std::ceil(n_min * 100) / 100) +
                         ", a larger max_lattice_velocity" +
                         (in.collision == Collision::BGK ? ", or collision \"trt\" (limit 0.002)" : ""));
  }
  const double re_lim = in.collision == Collision::BGK ? kMaxGridReynoldsBgk : kMaxGridReynoldsTrt;
  if (u.grid_reynolds() > re_lim) {
    // Re_g = u_lat / nu_lat falls like 1/N (auto dt) or 1/N^2 (fixed dt).
    const double p = in.coupling_interval > 0 ? 0.5 : 1.0;
    const double n_min = in.cells_per_diameter * std::pow(u.grid_reynolds() / re_lim, p);
    throw InputError("gas.lbm.cells_per_diameter",
                     "= " + format_number(in.cells_per_diameter) + " gives a grid Reynolds number u_lat/nu_lat = " +
                         format_number(u.grid_reynolds()) + " (u_lat " + format_number(u.lattice_velocity_max) +
                         ", tau " + format_number(u.tau) + ") above the stable limit " + format_number(re_lim) +
                         " for collision \"" + (in.collision == Collision::BGK ? "bgk" : "trt") +
                         "\"; use cells_per_diameter >= " + format_number(std::ceil(n_min * 100) / 100) +
                         (in.collision == Collision::BGK ? " or collision \"trt\" (limit 25)" : "") +
                         ", or a lower expected_max_velocity_m_per_s");
  }
  return u;
}

}  // namespace bedlab::lbm
