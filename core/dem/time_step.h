// The DEM time step: the one rule every run, test and benchmark takes (time_step_s) and the
// limits the contact effects refuse a dt above. The undamped collision time and the scene's
// refusal of run.dt_s above t_c / 5 are scene facts (scene.h collision_time_s, stable_dt_limit_s).
#pragma once

namespace bedlab {
struct Scene;
struct ParticleSpec;
}

namespace bedlab::dem {

// The dt the run uses: run.dt_s if set, else run.dt_fraction_of_collision_time x t_c; when
// that fraction is the default, also at most 0.04 / (2 eta_n omega_0) (resolves strong damping).
double time_step_s(const Scene& s);
// 2 eta_n omega_0 = c_n / m_ij of the fastest-damped pair (1/s); the dashpot's relaxation rate.
double normal_damping_rate_per_s(const ParticleSpec& p);
// Largest stable particle-particle dt: the undamped collision time of the lightest pair / 5
// (scene.h stable_dt_limit_s), and at most m_ij / c_n of that pair, half the explicit dashpot's
// stability limit (normal_damping_rate_per_s).
double pair_stable_dt_limit_s(const Scene& s);

}  // namespace bedlab::dem
