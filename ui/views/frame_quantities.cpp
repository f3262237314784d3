#include "views/frame_quantities.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedlab::views {

std::vector<float> particle_values(const Frame& f, ColourBy c, int id_bands) {
  const std::size_t n = f.count();
  std::vector<float> out(n, 0.0f);
  switch (c) {
    case ColourBy::VerticalVelocity:
      for (std::size_t i = 0; i < n && 3 * i + 2 < f.vel.size(); ++i) out[i] = f.vel[3 * i + kVerticalAxis];
      break;
    case ColourBy::Speed:
      for (std::size_t i = 0; i < n && 3 * i + 2 < f.vel.size(); ++i) {
        const float* v = &f.vel[3 * i];
        out[i] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      }
      break;
    case ColourBy::Size:
      for (std::size_t i = 0; i < n; ++i) out[i] = 1e3f * f.diameter[i];
      break;
    case ColourBy::IdStripes: {
      std::int64_t max_id = 0;
      for (auto id : f.id) max_id = std::max(max_id, id);
      const int bands = std::max(1, id_bands);
      for (std::size_t i = 0; i < n && i < f.id.size(); ++i)
        out[i] = static_cast<float>((f.id[i] * bands) / (max_id + 1));
      break;
    }
  }
  return out;
}

std::vector<std::size_t> visible_particles(const Frame& f, bool clip_to_slab) {
  std::vector<std::size_t> idx;
  idx.reserve(f.count());
  const double lo = f.box.z / 3.0, hi = 2.0 * f.box.z / 3.0;
  for (std::size_t i = 0; i < f.count(); ++i) {
    if (clip_to_slab) {
      const double z = f.pos[3 * i + 2];
      if (z < lo || z > hi) continue;
    }
    idx.push_back(i);
  }
  return idx;
}

ColourRange data_range(const std::vector<float>& v, bool symmetric) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (float x : v) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, double(x));
    hi = std::max(hi, double(x));
  }
  if (!(lo <= hi)) return {0, 1};
  if (symmetric) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m;
    hi = m;
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double pad = std::max(1e-6, 0.05 * std::abs(hi));
    lo -= pad;
    hi += pad;
  }
  return {lo, hi};
}

bool is_signed(ColourBy c) { return c == ColourBy::VerticalVelocity; }
bool is_signed(SliceField f) { return f == SliceField::VerticalGasVelocity; }

namespace {
const std::vector<float>* find(const std::map<std::string, std::vector<float>>& m, const char* key) {
  auto it = m.find(key);
  return it == m.end() ? nullptr : &it->second;
}
const char* key_of(SliceField f) {
  switch (f) {
    case SliceField::VerticalGasVelocity: return "gas_velocity_y_m_per_s";
    case SliceField::GasSpeed: return "gas_speed_m_per_s";
    case SliceField::Pressure: return "pressure_Pa";
    case SliceField::VoidFraction: return "void_fraction";
  }
  return "";
}
std::vector<float> values_of(const std::map<std::string, std::vector<float>>& m, SliceField field) {
  if (auto* v = find(m, key_of(field))) return *v;
  if (field == SliceField::GasSpeed) {
    const auto *ux = find(m, "gas_velocity_x_m_per_s"), *uy = find(m, "gas_velocity_y_m_per_s"),
               *uz = find(m, "gas_velocity_z_m_per_s");
    if (!uy) return {};
    std::vector<float> s(uy->size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      const float a = ux ? (*ux)[i] : 0.f, b = (*uy)[i], c = uz ? (*uz)[i] : 0.f;
      s[i] = std::sqrt(a * a + b * b + c * c);
    }
    return s;
  }
  return {};
}
}  // namespace

std::vector<float> slice_values(const GasSlice& s, SliceField field) {
  auto v = values_of(s.values, field);
  if (v.size() != std::size_t(s.nu) * std::size_t(s.nv)) return {};
  return v;
}

GasSlice extract_slice(const GasField3D& g, int normal_axis, double position_m) {
  GasSlice s;
  s.normal_axis = normal_axis;
  s.u_axis = normal_axis == 0 ? 1 : 0;
  s.v_axis = normal_axis == 2 ? 1 : 2;
  const int dims[3] = {g.nx, g.ny, g.nz};
  const double org[3] = {g.origin.x, g.origin.y, g.origin.z};
  const double sp[3] = {g.spacing.x, g.spacing.y, g.spacing.z};
  s.nu = dims[s.u_axis];
  s.nv = dims[s.v_axis];
  s.origin_u = org[s.u_axis];
  s.origin_v = org[s.v_axis];
  s.du = sp[s.u_axis];
  s.dv = sp[s.v_axis];
  const int nn = dims[normal_axis];
  int layer = sp[normal_axis] > 0 ? int(std::floor((position_m - org[normal_axis]) / sp[normal_axis])) : 0;
  layer = std::clamp(layer, 0, std::max(0, nn - 1));
  s.position_m = org[normal_axis] + (layer + 0.5) * sp[normal_axis];
  const std::size_t ncell = std::size_t(g.nx) * g.ny * g.nz;
  for (const auto& [name, vals] : g.values) {
    if (vals.size() != ncell) continue;
    std::vector<float> out(std::size_t(s.nu) * s.nv);
    for (int iv = 0; iv < s.nv; ++iv)
      for (int iu = 0; iu < s.nu; ++iu) {
        int ijk[3];
        ijk[normal_axis] = layer;
        ijk[s.u_axis] = iu;
        ijk[s.v_axis] = iv;
        out[std::size_t(iv) * s.nu + iu] = vals[(std::size_t(ijk[2]) * g.ny + ijk[1]) * g.nx + ijk[0]];
      }
    s.values[name] = std::move(out);
  }
  return s;
}

std::shared_ptr<const GasSlice> slice_for(const Frame& f, const ViewOptions& o) {
  if (o.slice_position_m && f.field) {
    const int axis = f.slice ? f.slice->normal_axis : 2;
    return std::make_shared<GasSlice>(extract_slice(*f.field, axis, *o.slice_position_m));
  }
  return f.slice;
}

}  // namespace bedlab::views
