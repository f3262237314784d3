// An immutable snapshot of the run, published by the solver for views and writers.
// Data flows one way: scene -> solvers -> Frame -> views / writers. SI units throughout.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/vec3.h"

namespace bedlab {

// A 2-D plane cut through a gas field (for the views). Cell (iu, iv) has value
// values[name][iv * nu + iu]; its centre is origin + (iu + 0.5) du e_u + (iv + 0.5) dv e_v.
struct GasSlice {
  int normal_axis = 2;        // 0 = x, 1 = y, 2 = z (mid-plane of the thin dimension by default)
  double position_m = 0;      // coordinate of the plane along normal_axis
  int u_axis = 0, v_axis = 1; // in-plane axes
  int nu = 0, nv = 0;
  double origin_u = 0, origin_v = 0, du = 0, dv = 0;  // m
  // e.g. "gas_velocity_y_m_per_s", "gas_speed_m_per_s", "pressure_Pa", "void_fraction"
  std::map<std::string, std::vector<float>> values;
};

// A whole 3-D gas field (for HDF5 snapshots). Cell (i,j,k) at index (k*ny + j)*nx + i.
struct GasField3D {
  int nx = 0, ny = 0, nz = 0;
  Vec3 origin, spacing;  // m
  std::map<std::string, std::vector<float>> values;
};

struct Frame {
  double time_s = 0;
  std::int64_t step = 0;
  double inlet_velocity_m_per_s = 0;
  std::string method;  // "dem", "cfd-dem", "lbm-dem"
  Vec3 box;            // domain size, m (origin at 0)
  // Particles (n entries; vectors interleaved xyz).
  std::vector<float> pos, vel, omega;  // 3n each
  std::vector<float> diameter;         // n
  std::vector<std::int64_t> id;        // n
  std::shared_ptr<const GasSlice> slice;     // may be null (no gas)
  std::shared_ptr<const GasField3D> field;   // may be null
  std::map<std::string, double> diagnostics; // SI unit in the key: "pressure_drop_Pa", "bed_height_m"
  std::size_t count() const { return diameter.size(); }
};

}  // namespace bedlab
