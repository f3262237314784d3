// DEM accuracy knob: the time step as a fraction of the collision time t_c.
// Reference problems (independent numbers):
//  - two-particle head-on collision: rebound / approach speed vs the set restitution e
//    (averaged over 4 impact phases within a step, so the error is not one lucky phase);
//  - same collision: peak overlap vs the damped oscillator x'' = -(x + 2 eta x'), x(0) = 0,
//    x'(0) = 1 (time in 1/omega_0, overlap in v0/omega_0, omega_0 = sqrt(k_n / m_ij)), integrated
//    here with RK4 at 1e5 steps per unit time;
//  - one particle resting on the floor: overlap vs m g / k_n (static balance).
#include <chrono>
#include <cmath>
#include <numbers>

#include "dem/contact_law.h"
#include "dem/damping.h"
#include "dem/time_step.h"
#include "engine/simulation.h"
#include "scene/scene.h"
#include "study_types.h"

namespace bedlab::cli::study {
namespace {

constexpr double kD = 0.9e-3, kRho = 1000, kKn = 1000, kE = 0.9, kV0 = 0.2;  // Table 1 material

Json dem_scene(double fraction, bool resting) {
  const double L = resting ? 4 * kD : 10 * kD;
  const char* face = resting ? "wall" : "open";
  return {{"version", 1},
          {"name", resting ? "study-dem-resting" : "study-dem-collision"},
          {"domain", {{"size_m", {L, L, L}}}},
          {"walls", {{"x_min", face}, {"x_max", face}, {"y_min", face}, {"y_max", face}, {"z_min", face}, {"z_max", face}}},
          {"gravity_m_per_s2", {0, resting ? -9.81 : 0.0, 0}},
          {"particles", {{"count", resting ? 1 : 2}, {"diameter_m", kD}, {"density_kg_per_m3", kRho},
                         {"size_distribution", {{"kind", "mono"}}},
                         {"material", {{"kn_N_per_m", kKn}, {"kt_N_per_m", 500}, {"restitution", kE}, {"friction", 0.0}}}}},
          {"packing", {{"kind", "lattice"}}},
          {"effects", {{"gravity", resting}, {"friction", false}, {"rotation", false}, {"walls", resting}}},
          {"run", {{"duration_s", 1.0}, {"dt_fraction_of_collision_time", fraction}}},
          {"output", {{"hdf5", false}}}};
}

// Peak of x for x'' = -(x + 2 eta x'), x(0) = 0, x'(0) = 1 (RK4, h = 1e-5).
double peak_overlap_reference(double eta) {
  double x = 0, v = 1;
  const double h = 1e-5;
  auto acc = [eta](double x_, double v_) { return -(x_ + 2 * eta * v_); };
  while (v > 0) {
    double k1x = v, k1v = acc(x, v);
    double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return x;
}

struct CollisionResult {
  double restitution = 0, peak_overlap = 0;
  long long steps = 0;
  double sim_time = 0;
};

// Head-on collision along x at closing speed kV0; the initial gap is shifted by `phase` of one
// step's closing distance so that contact starts at a different point within a step.
CollisionResult collide(const Scene& sc, double phase) {
  Particles p;
  p.resize(2);
  const double dt = dem::time_step_s(sc), c = 5 * kD;
  const double gap = 2 * kV0 * dt + phase * kV0 * dt;
  for (int i = 0; i < 2; ++i) {
    p.set_sphere(i, kD, kRho);
    p.id[i] = i;
    const double s = i == 0 ? -1 : 1;
    p.pos[i] = {c + s * 0.5 * (kD + gap), c, c};
    p.vel[i] = {-s * 0.5 * kV0, 0, 0};
  }
  Simulation sim(sc, p);
  CollisionResult r;
  bool touched = false;
  for (long long n = 0; n < 100000; ++n) {
    sim.step();
    const Particles& q = sim.particles();
    const double dist = q.pos[1].x - q.pos[0].x, vrel = q.vel[1].x - q.vel[0].x;
    r.peak_overlap = std::max(r.peak_overlap, kD - dist);
    if (dist < kD) touched = true;
    if (touched && dist > kD && vrel > 0) {
      r.restitution = vrel / kV0;
      break;
    }
  }
  r.steps = sim.step_count();
  r.sim_time = sim.time_s();
  return r;
}

}  // namespace

std::vector<Point> run_dem(const Options& o) {
  std::vector<Point> out;
  std::vector<double> fractions = o.quick ? std::vector<double>{0.1, 0.02}
                                          : std::vector<double>{0.19, 0.1, 0.05, 0.02, 0.01, 0.005};
  Material mat;
  mat.restitution = kE;
  const double eta = dem::eta_normal(mat);
  const double m = kRho * std::numbers::pi * kD * kD * kD / 6;
  const double omega0 = std::sqrt(kKn / (0.5 * m));
  const double peak_ref = peak_overlap_reference(eta) * kV0 / omega0;
  using clock = std::chrono::steady_clock;
  for (double f : fractions) {
    char setting[32];
    std::snprintf(setting, sizeof setting, "%g", f);
    Scene sc = parse_scene(dem_scene(f, false));
    auto t0 = clock::now();
    double e_err = 0, e_mean = 0, peak_mean = 0;
    long long steps = 0;
    double sim_t = 0;
    const double phases[4] = {0, 0.25, 0.5, 0.75};
    for (double ph : phases) {
      CollisionResult r = collide(sc, ph);
      e_err += std::abs(r.restitution / kE - 1) / 4;
      e_mean += r.restitution / 4;
      peak_mean += r.peak_overlap / 4;
      steps += r.steps;
      sim_t += r.sim_time;
    }
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    Point p{"DEM", "two-particle collision (4 phases)", "dt / t_c", setting, f, "restitution vs set e", e_mean, kE};
    p.wall_s = wall;
    p.steps = steps;
    p.sim_time_s = sim_t;
    p.note = "error = mean of abs(e / e_set - 1) over the phases";
    p.error = e_err;  // mean of the per-phase errors, not the error of the mean
    finish_point(p, o, out);
    Point q = p;
    q.error = -1;
    q.error_name = "peak overlap vs damped oscillator";
    q.measured = peak_mean;
    q.reference = peak_ref;
    q.note = "same runs as the restitution row (wall time shared)";
    finish_point(q, o, out);

    // Resting particle: starts touching the floor at rest, rings down over 300 wall t_c.
    Scene rs = parse_scene(dem_scene(f, true));
    Particles one;
    one.resize(1);
    one.set_sphere(0, kD, kRho);
    one.id[0] = 0;
    one.pos[0] = {2 * kD, 0.5 * kD, 2 * kD};
    auto t1 = clock::now();
    Simulation sim(rs, one);
    const double tc_wall = std::numbers::pi * std::sqrt(m / kKn);
    sim.advance_to(300 * tc_wall);
    const double overlap = 0.5 * kD - sim.particles().pos[0].y;
    Point w{"DEM", "one particle resting on the floor", "dt / t_c", setting, f, "resting overlap vs m g / k_n",
            overlap, m * 9.81 / kKn};
    w.wall_s = std::chrono::duration<double>(clock::now() - t1).count();
    w.steps = sim.step_count();
    w.sim_time_s = sim.time_s();
    w.note = "static balance: exact for any stable dt once the ringing has decayed";
    finish_point(w, o, out);
  }
  return out;
}

}  // namespace bedlab::cli::study
