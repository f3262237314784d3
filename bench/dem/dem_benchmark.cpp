#include "dem_benchmark.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <numbers>
#include <nlohmann/json.hpp>

#include "cfd/drag_law.h"
#include "metrics/bed_metrics.h"
#include "dem/contact_effect.h"
#include "dem/parallel.h"
#include "dem/wall_effect.h"
#include "engine/simulation.h"

namespace bedlab::bench {

Scene dem_peers_scene() {
  Scene s;
  s.name = "dem-bench-peers";
  s.box_m = {28.8e-3, 57.6e-3, 5.4e-3};
  s.particles.count = 6144;
  s.particles.diameter_m = 0.9e-3;
  s.particles.density_kg_per_m3 = 1000;
  s.particles.sizes.kind = "uniform";            // d uniform in [0.855, 0.945] mm
  s.particles.material.normal_damping = "textbook";
  s.particles.material.damping_mass = "nominal";  // gamma_n fixed from the nominal sphere
  s.particles.material.tangential_damping = 0;    // no tangential dashpot (dampflag 0)
  s.packing.kind = "lattice";
  s.packing.seed = 20240607;                      // = gen_data.py, bit for bit
  s.packing.lattice_spacing_m = {0.96e-3, 0.96e-3, 1.08e-3};
  s.packing.initial_speed_m_per_s = 0.05;
  s.gas.model = GasModel::None;
  s.run.dt_s = 2e-6;
  s.run.neighbour_skin_m = 1.35e-4;
  return s;
}

PrescribedGasDrag::PrescribedGasDrag(const Scene& s, double u_superficial_m_per_s)
    : u_(u_superficial_m_per_s),
      rho_(s.gas.density_kg_per_m3),
      mu_(s.gas.viscosity_Pa_s),
      box_(s.box_m),
      law_(cfd::make_drag_law(s.gas.drag)) {
  slab_ = 2 * s.particles.diameter_m;
  nslab_ = std::max(1, static_cast<int>(box_.y / slab_));
  slab_ = box_.y / nslab_;
}

PrescribedGasDrag::~PrescribedGasDrag() = default;

void PrescribedGasDrag::kick(Particles& p, double dt) {
  // Void fraction per slab: 1 - sum V_i / V_slab, each particle counted in its centre's slab.
  std::vector<double> solid(nslab_, 0.0);
  const double v_slab = box_.x * box_.z * slab_;
  auto slab_of = [&](double y) { return std::clamp(static_cast<int>(y / slab_), 0, nslab_ - 1); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    solid[slab_of(p.pos[i].y)] += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  // Static index ranges, as the engine's threads own the particles (dem/contact_effect.h):
  // a serial kick would move every velocity's cache line to one core between the steps.
  const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) if (dem::parallel(n))
  for (long i = 0; i < n; ++i) {
    if (!(p.inv_mass[i] > 0)) continue;
    const double eps = std::clamp(1.0 - solid[slab_of(p.pos[i].y)] / v_slab, 0.3, 1.0);
    const Vec3 u{0, u_ / eps, 0};  // interstitial gas velocity
    const Vec3 slip = u - p.vel[i];
    cfd::DragInput in;
    in.eps = eps;
    in.d = 2 * p.radius[i];
    in.slip = norm(slip);
    in.rho = rho_;
    in.mu = mu_;
    // Total fluid force of a particle in a uniform bed: F_d / eps (drag_law.h).
    const double beta = law_->coefficient(in) / eps;
    const double a = beta * p.inv_mass[i] * dt;
    p.vel[i] += (a / (1 + a)) * slip;  // implicit in v: stable for any beta dt / m
  }
}

namespace {
template <class E>
const E* find_effect(const Simulation& sim) {
  for (const auto& e : sim.effects())
    if (auto* c = dynamic_cast<const E*>(e.get())) return c;
  return nullptr;
}

long long chunk_moves(const Simulation& sim) {  // the threads' row chunks moved by their speed
  const auto* c = find_effect<dem::ContactEffect>(sim);
  return c ? c->chunk_moves() : 0;
}

std::vector<double> thread_busy(const Simulation& sim) {  // (ContactEffect::thread_busy_s)
  const auto* c = find_effect<dem::ContactEffect>(sim);
  return c ? c->thread_busy_s() : std::vector<double>{};
}

double list_build_s(const Simulation& sim) {
  const auto* c = find_effect<dem::ContactEffect>(sim);
  return c ? c->list_build_s() : 0.0;
}

long long builds(const Simulation& sim) {
  const auto* c = find_effect<dem::ContactEffect>(sim);
  return c ? c->neighbors().builds() : 0;
}

// Pair and wall contacts touching now, summed over `samples` evenly spaced steps of the phase.
struct ContactTally {
  double pairs = 0, walls = 0;
  int samples = 0;
  void add(const Simulation& sim) {
    if (const auto* c = find_effect<dem::ContactEffect>(sim)) pairs += c->touching_pairs(sim.particles());
    if (const auto* w = find_effect<dem::WallEffect>(sim)) walls += w->touching(sim.particles());
    ++samples;
  }
};

// Times `steps` steps (only Simulation::step; the prescribed drag, when given, is applied
// between steps and not timed).
nlohmann::ordered_json timed(Simulation& sim, long steps, PrescribedGasDrag* drag = nullptr) {
  using clock = std::chrono::steady_clock;
  const long long b0 = builds(sim), m0 = chunk_moves(sim);
  const std::vector<double> busy0 = thread_busy(sim);
  const double build0 = list_build_s(sim);
  ContactTally tally;
  constexpr int kSamples = 10;
  double wall = 0;
  const long every = std::max(1L, steps / kSamples);
  auto t0 = clock::now();
  for (long k = 0; k < steps;) {
    // With no drag, the steps up to the next sample in one call (several to a parallel region).
    const long n = drag ? 1 : std::min(steps - k, every - k % every);
    sim.steps(n);
    k += n;
    if (drag || k % every == 0) {
      wall += std::chrono::duration<double>(clock::now() - t0).count();
      if (drag) drag->kick(sim.particles(), sim.dt_s());
      if (k % every == 0) tally.add(sim);
      t0 = clock::now();
    }
  }
  wall += std::chrono::duration<double>(clock::now() - t0).count();
  const double n = static_cast<double>(sim.particles().size());
  const BedMetrics m = bed_metrics(sim.particles(), sim.scene().box_m);
  nlohmann::ordered_json out = {{"particle_steps_per_s", n * steps / wall},
                                {"wall_s", wall},
                                {"neighbour_builds", builds(sim) - b0},
                                {"list_build_s", list_build_s(sim) - build0},
                                {"chunk_moves", chunk_moves(sim) - m0},
                                {"pair_contacts_per_particle", 2 * tally.pairs / tally.samples / n},
                                {"wall_contacts", tally.walls / tally.samples},
                                {"bed_height_m", m.bed_height_m}};
  // Each thread's busy seconds in the kernels and the passes (2+ threads): the rest of wall_s is
  // its waits at the barriers, the list builds (list_build_s) and the steps' forks and joins.
  const std::vector<double> busy1 = thread_busy(sim);
  if (busy1.size() >= 4 && busy1.size() == busy0.size()) {
    std::vector<double> kern, pass;
    for (std::size_t t = 0; 2 * t + 1 < busy1.size(); ++t) {
      kern.push_back(busy1[2 * t] - busy0[2 * t]);
      pass.push_back(busy1[2 * t + 1] - busy0[2 * t + 1]);
    }
    out["thread_busy_s"] = {{"kernels", kern}, {"passes", pass}};
  }
  return out;
}
}  // namespace

namespace {
// The settled bed for --settled-cache: raw doubles of pos, vel, omega, radius, mass, inv_mass,
// inv_inertia and the ids.
bool load_bed(const std::string& path, Particles& p) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::uint64_t n = 0;
  bool ok = std::fread(&n, sizeof n, 1, f) == 1 && n == p.size();
  auto rd = [&](auto& v) { ok = ok && std::fread(v.data(), sizeof v[0], v.size(), f) == v.size(); };
  rd(p.pos); rd(p.vel); rd(p.omega); rd(p.radius); rd(p.mass); rd(p.inv_mass); rd(p.inv_inertia); rd(p.id);
  std::fclose(f);
  return ok;
}
void save_bed(const std::string& path, const Particles& p) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  const std::uint64_t n = p.size();
  std::fwrite(&n, sizeof n, 1, f);
  auto wr = [&](const auto& v) { std::fwrite(v.data(), sizeof v[0], v.size(), f); };
  wr(p.pos); wr(p.vel); wr(p.omega); wr(p.radius); wr(p.mass); wr(p.inv_mass); wr(p.inv_inertia); wr(p.id);
  std::fclose(f);
}
}  // namespace

std::string run_dem_benchmark(int threads, long steps, const std::string& lammps) {
  return run_dem_benchmark(threads, steps, lammps, DemBenchOptions{});
}

std::string run_dem_benchmark(int threads, long steps, const std::string& lammps, const DemBenchOptions& o) {
  auto want = [&](const char* ph) {
    return o.phases.empty() || std::find(o.phases.begin(), o.phases.end(), ph) != o.phases.end();
  };
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  Simulation sim(dem_peers_scene());
  nlohmann::ordered_json out;
  auto finish = [&] {
    if (!lammps.empty()) {  // the peer's figures of the same run: ratios per phase timed here
      const auto peer = nlohmann::ordered_json::parse(lammps);
      out["lammps_same_run"] = peer;
      for (const char* ph : {"settling", "settled"})
        if (out.contains(ph) && peer.contains(ph) && peer[ph].get<double>() > 0)
          out["ratio_vs_lammps"][ph] = out[ph]["particle_steps_per_s"].get<double>() / peer[ph].get<double>();
    }
    omp_set_num_threads(saved);
    return out.dump();
  };
  out["threads"] = threads;
  out["steps"] = steps;
  out["particles"] = sim.particles().size();
  if (want("settling")) out["settling"] = timed(sim, steps);
  if (!want("settled") && !want("fluidised")) return finish();
  Particles bed = sim.particles();
  if (!o.settled_cache.empty() && load_bed(o.settled_cache, bed)) {
    sim.restore(bed, 0.2, 100000);
  } else {
    sim.advance_to(0.2);
    if (!o.settled_cache.empty()) save_bed(o.settled_cache, sim.particles());
  }
  if (want("settled")) out["settled"] = timed(sim, steps);
  const BedMetrics m = bed_metrics(sim.particles(), sim.scene().box_m);
  out["top_centre_m"] = m.top_centre_m;
  out["bed_height_m"] = m.bed_height_m;
  out["bed_void_fraction"] = m.bed_void_fraction;
  if (!want("fluidised")) return finish();
  // Fluidised: the settled bed under the prescribed gas at kFluidisedU, untimed for 0.05 s
  // (the bed expands and keeps moving), then timed.
  PrescribedGasDrag drag(sim.scene(), kFluidisedU);
  while (sim.time_s() < 0.25 - 0.5 * sim.dt_s()) {
    sim.step();
    drag.kick(sim.particles(), sim.dt_s());
  }
  if (want("fluidised")) {
    out["fluidised"] = timed(sim, steps, &drag);
    out["fluidised"]["superficial_gas_velocity_m_per_s"] = kFluidisedU;
  }
  return finish();
}

}  // namespace bedlab::bench
