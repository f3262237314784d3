// A fixed, fully deterministic Frame for the view tests and the visual regression image:
// n particles in a loose lattice with hashed jitter, a velocity field with a "bubble", and a
// gas slice at the mid-plane of z. Header-only so tests and tools share it.
#pragma once
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>

#include "model/frame.h"

namespace bedlab::synth {

inline double hash01(std::uint64_t i, std::uint64_t salt) {
  std::uint64_t x = i * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull;
  x ^= x >> 31; x *= 0x94D049BB133111EBull; x ^= x >> 29;
  return double(x >> 11) * (1.0 / 9007199254740992.0);
}

inline Frame synthetic_frame(std::size_t n = 6144, double t = 0.25, double u_inlet = 1.2) {
  Frame f;
  f.time_s = t;
  f.step = 12345;
  f.inlet_velocity_m_per_s = u_inlet;
  f.method = "cfd-dem";
  f.box = {0.024, 0.072, 0.006};
  const double d = 0.9e-3;
  const int nx = 24, nz = 6;  // lattice columns in x and z; rows stack up in y
  f.pos.resize(3 * n); f.vel.resize(3 * n); f.omega.assign(3 * n, 0.f);
  f.diameter.resize(n); f.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = int(i % nx), iz = int((i / nx) % nz), iy = int(i / (nx * nz));
    const double x = (ix + 0.5) * 1.0e-3 + 0.1e-3 * (hash01(i, 1) - 0.5);
    const double y = (iy + 0.5) * 1.0e-3 + 0.1e-3 * (hash01(i, 2) - 0.5);
    const double z = (iz + 0.5) * 1.0e-3 + 0.5e-3 * (hash01(i, 4) - 0.5);
    f.pos[3 * i] = float(x); f.pos[3 * i + 1] = float(y); f.pos[3 * i + 2] = float(z);
    // A rising column in the middle, sinking at the walls.
    const double s = std::sin(std::numbers::pi * x / f.box.x);
    f.vel[3 * i] = float(0.02 * std::sin(6.283 * y / 0.04));
    f.vel[3 * i + 1] = float(0.15 * (s * s - 0.5) * std::exp(-y / 0.05));
    f.vel[3 * i + 2] = 0.f;
    f.diameter[i] = float(d * (0.95 + 0.1 * hash01(i, 3)));
    f.id[i] = std::int64_t(i);
  }
  auto slice = std::make_shared<GasSlice>();
  slice->normal_axis = 2; slice->position_m = 0.5 * f.box.z;
  slice->u_axis = 0; slice->v_axis = 1;
  slice->nu = 24; slice->nv = 72;
  slice->du = f.box.x / slice->nu; slice->dv = f.box.y / slice->nv;
  auto& uy = slice->values["gas_velocity_y_m_per_s"];
  auto& p = slice->values["pressure_Pa"];
  auto& eps = slice->values["void_fraction"];
  for (int iv = 0; iv < slice->nv; ++iv)
    for (int iu = 0; iu < slice->nu; ++iu) {
      const double x = (iu + 0.5) * slice->du, y = (iv + 0.5) * slice->dv;
      const double bubble = std::exp(-(std::pow(x - 0.012, 2) + std::pow(y - 0.03, 2)) / (2 * 0.004 * 0.004));
      uy.push_back(float(u_inlet * (0.4 + 1.2 * bubble)));
      p.push_back(float(600.0 * (1.0 - y / f.box.y)));
      eps.push_back(float(0.4 + 0.5 * bubble));
    }
  f.slice = slice;
  f.diagnostics["pressure_drop_Pa"] = 587.5;
  f.diagnostics["bed_height_m"] = 0.043;
  return f;
}

}  // namespace bedlab::synth
