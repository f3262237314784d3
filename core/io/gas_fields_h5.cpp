#include "io/gas_fields_h5.h"

#include "io/h5_util.h"

namespace bedlab::h5 {

namespace {
std::vector<double> vec(const Vec3& v) { return {v.x, v.y, v.z}; }

Vec3 vec3_attr(hid_t obj, const std::string& name) {
  std::vector<double> v = read_attr_doubles(obj, name);
  if (v.size() != 3) fail("attribute '" + name + "' must hold 3 numbers");
  return {v[0], v[1], v[2]};
}

std::string dims_text(const std::vector<hsize_t>& d) {
  std::string s;
  for (std::size_t i = 0; i < d.size(); ++i) s += (i ? " x " : "") + std::to_string(d[i]);
  return s;
}
}  // namespace

void write_gas_field(hid_t snapshot_group, const GasField3D& f, Storage storage) {
  const std::size_t cells = static_cast<std::size_t>(f.nx) * f.ny * f.nz;
  if (f.nx < 0 || f.ny < 0 || f.nz < 0) fail("gas field has negative dimensions");
  Handle g(check(H5Gcreate2(snapshot_group, "gas", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group 'gas'"));
  write_attr(g, "nx", std::int64_t{f.nx});
  write_attr(g, "ny", std::int64_t{f.ny});
  write_attr(g, "nz", std::int64_t{f.nz});
  write_attr(g, "origin", vec(f.origin));
  write_attr(g, "spacing", vec(f.spacing));
  const std::vector<hsize_t> dims{hsize_t(f.nz), hsize_t(f.ny), hsize_t(f.nx)};
  for (const auto& [name, values] : f.values) {
    if (values.size() != cells)
      fail("gas field '" + name + "' has " + std::to_string(values.size()) + " values for " +
           std::to_string(cells) + " cells");
    write_dataset(g, name, dims, values.data(), storage);
    Handle ds(check(H5Dopen2(g, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'"));
    write_attr(ds, "origin", vec(f.origin));
    write_attr(ds, "spacing", vec(f.spacing));
  }
}

void write_gas_slice(hid_t snapshot_group, const GasSlice& s, Storage storage) {
  const std::size_t cells = static_cast<std::size_t>(s.nu) * s.nv;
  if (s.nu < 0 || s.nv < 0) fail("gas slice has negative dimensions");
  Handle g(check(H5Gcreate2(snapshot_group, "gas_slice", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "create group 'gas_slice'"));
  write_attr(g, "normal_axis", std::int64_t{s.normal_axis});
  write_attr(g, "u_axis", std::int64_t{s.u_axis});
  write_attr(g, "v_axis", std::int64_t{s.v_axis});
  write_attr(g, "nu", std::int64_t{s.nu});
  write_attr(g, "nv", std::int64_t{s.nv});
  write_attr(g, "position_m", s.position_m);
  write_attr(g, "origin_u", s.origin_u);
  write_attr(g, "origin_v", s.origin_v);
  write_attr(g, "du", s.du);
  write_attr(g, "dv", s.dv);
  for (const auto& [name, values] : s.values) {
    if (values.size() != cells)
      fail("gas slice '" + name + "' has " + std::to_string(values.size()) + " values for " +
           std::to_string(cells) + " cells");
    write_dataset(g, name, {hsize_t(s.nv), hsize_t(s.nu)}, values.data(), storage);
  }
}

std::shared_ptr<const GasField3D> read_gas_field(hid_t snapshot_group) {
  if (!has_link(snapshot_group, "gas")) return nullptr;
  Handle g(check(H5Gopen2(snapshot_group, "gas", H5P_DEFAULT), "open group 'gas'"));
  auto f = std::make_shared<GasField3D>();
  f->nx = static_cast<int>(read_attr_int(g, "nx"));
  f->ny = static_cast<int>(read_attr_int(g, "ny"));
  f->nz = static_cast<int>(read_attr_int(g, "nz"));
  f->origin = vec3_attr(g, "origin");
  f->spacing = vec3_attr(g, "spacing");
  const std::vector<hsize_t> expect{hsize_t(f->nz), hsize_t(f->ny), hsize_t(f->nx)};
  for (const std::string& name : link_names(g)) {
    std::vector<hsize_t> dims;
    std::vector<float> v = read_floats(g, name, &dims);
    if (dims != expect) fail("gas field '" + name + "' has shape " + dims_text(dims) + ", expected " + dims_text(expect));
    f->values[name] = std::move(v);
  }
  return f;
}

std::shared_ptr<const GasSlice> read_gas_slice(hid_t snapshot_group) {
  if (!has_link(snapshot_group, "gas_slice")) return nullptr;
  Handle g(check(H5Gopen2(snapshot_group, "gas_slice", H5P_DEFAULT), "open group 'gas_slice'"));
  auto s = std::make_shared<GasSlice>();
  s->normal_axis = static_cast<int>(read_attr_int(g, "normal_axis"));
  s->u_axis = static_cast<int>(read_attr_int(g, "u_axis"));
  s->v_axis = static_cast<int>(read_attr_int(g, "v_axis"));
  s->nu = static_cast<int>(read_attr_int(g, "nu"));
  s->nv = static_cast<int>(read_attr_int(g, "nv"));
  s->position_m = read_attr_double(g, "position_m");
  s->origin_u = read_attr_double(g, "origin_u");
  s->origin_v = read_attr_double(g, "origin_v");
  s->du = read_attr_double(g, "du");
  s->dv = read_attr_double(g, "dv");
  const std::vector<hsize_t> expect{hsize_t(s->nv), hsize_t(s->nu)};
  for (const std::string& name : link_names(g)) {
    std::vector<hsize_t> dims;
    std::vector<float> v = read_floats(g, name, &dims);
    if (dims != expect) fail("gas slice '" + name + "' has shape " + dims_text(dims) + ", expected " + dims_text(expect));
    s->values[name] = std::move(v);
  }
  return s;
}

}  // namespace bedlab::h5
