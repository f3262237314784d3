#include "cfd/gas_frame.h"

#include <memory>

#include "cfd/cfd_gas_effect.h"
#include "cfd/face_interp.h"

namespace bedlab::cfd {

namespace {
// The four cell-centred values of a cell.
struct CellValues {
  double vy, speed, p, eps;
};
CellValues cell_values(const GasState& s, int c) {
  const Vec3 u = cell_velocity(s, c);
  return {u.y, norm(u), s.p[c], s.eps[c]};
}
}  // namespace

GasSlice make_gas_slice(const GasState& s) {
  const Grid& g = s.grid;
  GasSlice sl;
  sl.normal_axis = 2;
  sl.u_axis = 0;
  sl.v_axis = 1;
  sl.position_m = 0.5 * g.length(2);
  sl.nu = g.n[0];
  sl.nv = g.n[1];
  sl.origin_u = sl.origin_v = 0;
  sl.du = g.h[0];
  sl.dv = g.h[1];
  // The mid-plane cuts cell nz/2 (odd nz) or lies between cells nz/2-1 and nz/2 (even nz: mean).
  const int k_hi = g.n[2] / 2, k_lo = (g.n[2] % 2) ? k_hi : k_hi - 1;
  auto& vy = sl.values["gas_velocity_y_m_per_s"];
  auto& sp = sl.values["gas_speed_m_per_s"];
  auto& pr = sl.values["pressure_Pa"];
  auto& ep = sl.values["void_fraction"];
  const std::size_t n = static_cast<std::size_t>(sl.nu) * sl.nv;
  vy.resize(n);
  sp.resize(n);
  pr.resize(n);
  ep.resize(n);
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const CellValues a = cell_values(s, g.cell(i, j, k_lo)), b = cell_values(s, g.cell(i, j, k_hi));
      const std::size_t o = static_cast<std::size_t>(j) * sl.nu + i;
      vy[o] = static_cast<float>(0.5 * (a.vy + b.vy));
      sp[o] = static_cast<float>(0.5 * (a.speed + b.speed));
      pr[o] = static_cast<float>(0.5 * (a.p + b.p));
      ep[o] = static_cast<float>(0.5 * (a.eps + b.eps));
    }
  return sl;
}

GasField3D make_gas_field(const GasState& s) {
  const Grid& g = s.grid;
  GasField3D f;
  f.nx = g.n[0];
  f.ny = g.n[1];
  f.nz = g.n[2];
  f.origin = Vec3{0, 0, 0};
  f.spacing = Vec3{g.h[0], g.h[1], g.h[2]};
  auto& vy = f.values["gas_velocity_y_m_per_s"];
  auto& sp = f.values["gas_speed_m_per_s"];
  auto& pr = f.values["pressure_Pa"];
  auto& ep = f.values["void_fraction"];
  const int nc = g.cells();
  vy.resize(nc);
  sp.resize(nc);
  pr.resize(nc);
  ep.resize(nc);
  for (int c = 0; c < nc; ++c) {  // cell index (k*ny + j)*nx + i, as GasField3D
    const CellValues v = cell_values(s, c);
    vy[c] = static_cast<float>(v.vy);
    sp[c] = static_cast<float>(v.speed);
    pr[c] = static_cast<float>(v.p);
    ep[c] = static_cast<float>(v.eps);
  }
  return f;
}

void CfdGasEffect::fill_frame(Frame& f) const {
  f.slice = std::make_shared<const GasSlice>(make_gas_slice(state_));
  f.field = std::make_shared<const GasField3D>(make_gas_field(state_));
}

}  // namespace bedlab::cfd
