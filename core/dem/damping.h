// Normal damping ratio eta_n from the restitution coefficient of the scene's material: used by
// the contact law (contact_law.h) and by the time-step rule (time_step.h).
#pragma once

namespace bedlab {
struct Material;
}

namespace bedlab::dem {

// eta = -ln e / sqrt(pi^2 + ln^2 e): exact for the linear dashpot WITHOUT the max(0, ...)
// cut-off (force allowed to turn attractive). With the cut-off it yields a higher e.
double eta_textbook(double restitution);
// Restitution obtained with the seed's cut-off for damping factor eta, by integrating the
// 1-DOF contact ODE  x'' = -(x + 2 eta x')  (time in 1/omega_0, x' = 1 at impact) with RK4 until
// the force x + 2 eta x' reaches zero (or x = 0 for eta = 0); e = -x'(end). The particles then
// separate force-free, so this is the rebound velocity ratio.
double restitution_with_cutoff(double eta);
// Inverse of restitution_with_cutoff (bisection; monotone decreasing in eta). e = 1 -> 0.
double eta_exact(double restitution);
// eta_n for a material: "exact" (default) or "textbook".
double eta_normal(const Material& m);

}  // namespace bedlab::dem
