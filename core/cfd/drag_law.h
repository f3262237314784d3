// Drag closures of CFD-DEM (one small class per law, picked by name from scene.gas.drag).
//
// Convention (model A of Anderson & Jackson; Zhou et al. 2010, J. Fluid Mech. 661:482): a law
// returns the per-particle coefficient beta_p (kg/s) of the DRAG part of the fluid force,
//     F_d = beta_p (u - v),
// where u is the interstitial gas velocity at the particle and v the particle velocity. F_d
// excludes the particle's share of the mean pressure gradient; the particle's total fluid force
// is F_d - V_p grad p (and the hydrostatic buoyancy), which in a uniform bed equals F_d / eps,
// and the gas momentum carries -eps grad p - sum F_d / V. Hence for a uniform bed
//     -dp/dy = n F_d / eps = n F_total   (n = particles per unit volume).
#pragma once
#include <memory>
#include <string>

namespace bedlab::cfd {

struct DragInput {
  double eps = 1;      // void fraction at the particle
  double d = 0;        // particle diameter, m
  double slip = 0;     // |u - v|, interstitial, m/s
  double rho = 1.14;   // gas density, kg/m^3
  double mu = 1.8e-5;  // gas viscosity, Pa s
  double d_mean = 0;   // Sauter mean diameter (polydisperse correction only; 0: use d)
};

// Particle Reynolds number on the superficial slip velocity: Re = rho eps |u - v| d / mu.
inline double reynolds(const DragInput& in, double d) { return in.rho * in.eps * in.slip * d / in.mu; }

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  virtual std::string name() const = 0;
  // beta_p in kg/s with F_d = beta_p (u - v). Finite for slip = 0 and eps = 1.
  virtual double coefficient(const DragInput& in) const = 0;
};

// "beetstra" | "gidaspow" | "difelice". Throws InputError("gas.drag", ...) for another name.
std::unique_ptr<DragLaw> make_drag_law(const std::string& name, bool polydisperse_correction = false);

}  // namespace bedlab::cfd
