#include "io/checkpoint.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/errors.h"
#include "io/atomic_file.h"
#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"  // kBedlabVersion

namespace bedlab {

using h5::Handle;
namespace fs = std::filesystem;

namespace {

const char* const kVecNames[] = {"position", "velocity", "angular_velocity", "force", "torque"};
const char* const kScalarNames[] = {"radius", "mass", "inv_mass", "inv_inertia"};

const std::vector<Vec3>& vec_field(const Particles& p, int k) {
  const std::vector<Vec3>* f[] = {&p.pos, &p.vel, &p.omega, &p.force, &p.torque};
  return *f[k];
}
std::vector<Vec3>& vec_field(Particles& p, int k) {
  std::vector<Vec3>* f[] = {&p.pos, &p.vel, &p.omega, &p.force, &p.torque};
  return *f[k];
}
const std::vector<double>& scalar_field(const Particles& p, int k) {
  const std::vector<double>* f[] = {&p.radius, &p.mass, &p.inv_mass, &p.inv_inertia};
  return *f[k];
}
std::vector<double>& scalar_field(Particles& p, int k) {
  std::vector<double>* f[] = {&p.radius, &p.mass, &p.inv_mass, &p.inv_inertia};
  return *f[k];
}

// Dataset names under /extra_state. Effect keys are "<effect>/<array>" and HDF5 reads '/' as a
// path separator, so '%' and '/' are stored as "%25" and "%2F" (and a key "." as "%2E").
std::string encode_key(const std::string& key) {
  if (key == ".") return "%2E";
  std::string out;
  for (char c : key) {
    if (c == '%') out += "%25";
    else if (c == '/') out += "%2F";
    else out += c;
  }
  return out;
}
std::string decode_key(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '%' && i + 2 < name.size()) {
      const std::string code = name.substr(i + 1, 2);
      if (code == "25") { out += '%'; i += 2; continue; }
      if (code == "2F") { out += '/'; i += 2; continue; }
      if (code == "2E") { out += '.'; i += 2; continue; }
    }
    out += name[i];
  }
  return out;
}

void refuse_non_finite(const Particles& p, double time_s) {
  auto bad = [&](const char* field, std::size_t i) {
    throw NumericalError("checkpoint refused at t = " + std::to_string(time_s) + " s: particle " + std::to_string(i) +
                         " (id " + (i < p.id.size() ? std::to_string(p.id[i]) : std::string("?")) + ") has a non-finite " +
                         field + "; the previous checkpoint is kept");
  };
  for (int k = 0; k < 5; ++k) {
    const auto& f = vec_field(p, k);
    for (std::size_t i = 0; i < std::min(f.size(), p.n_local); ++i)
      if (!std::isfinite(f[i].x) || !std::isfinite(f[i].y) || !std::isfinite(f[i].z)) bad(kVecNames[k], i);
  }
  for (int k = 0; k < 4; ++k) {
    const auto& f = scalar_field(p, k);
    for (std::size_t i = 0; i < std::min(f.size(), p.n_local); ++i)
      if (!std::isfinite(f[i])) bad(kScalarNames[k], i);
  }
}

void write_state(const std::string& temp, const Particles& p, double time_s, std::int64_t step, const Json& scene,
                 const ExtraState& extra) {
  const std::size_t n = p.n_local;
  Handle fapl = h5::file_access(true);
  Handle file(h5::check(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "cannot create the temp file"));
  h5::write_attr(file, "format", std::string(kCheckpointFormat));
  h5::write_attr(file, "format_version", kCheckpointFormatVersion);
  h5::write_attr(file, "bedlab_version", std::string(kBedlabVersion));
  h5::write_attr(file, "time_s", time_s);
  h5::write_attr(file, "step", step);
  h5::write_attr(file, "n_local", static_cast<std::int64_t>(n));
  h5::write_attr(file, "scene_json", scene.dump(-1, ' ', false, Json::error_handler_t::replace));
  for (int k = 0; k < 5; ++k) {
    const auto& f = vec_field(p, k);
    if (f.size() < n) throw std::invalid_argument(std::string("checkpoint: Particles::") + kVecNames[k] + " is shorter than n_local");
    h5::write_dataset(file, kVecNames[k], {n, 3}, reinterpret_cast<const double*>(f.data()));
  }
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be 3 packed doubles");
  for (int k = 0; k < 4; ++k) {
    const auto& f = scalar_field(p, k);
    if (f.size() < n) throw std::invalid_argument(std::string("checkpoint: Particles::") + kScalarNames[k] + " is shorter than n_local");
    h5::write_dataset(file, kScalarNames[k], {n}, f.data());
  }
  if (p.id.size() < n) throw std::invalid_argument("checkpoint: Particles::id is shorter than n_local");
  h5::write_dataset(file, "id", {n}, p.id.data());
  Handle g(h5::check(H5Gcreate2(file, "extra_state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create /extra_state"));
  for (const auto& [key, values] : extra) h5::write_dataset(g, encode_key(key), {values.size()}, values.data());
  g.reset();
  h5::write_attr(file, "complete", std::int64_t{1});
  h5::close_file(file, "close the temp file");
}

}  // namespace

void write_checkpoint(const std::string& path, const Particles& particles, double time_s, std::int64_t step,
                      const Json& scene, const ExtraState& extra_state) {
  for (const auto& kv : extra_state)
    if (kv.first.empty()) throw std::invalid_argument("checkpoint: an extra_state key is empty");
  if (!std::isfinite(time_s)) throw NumericalError("checkpoint refused: time is not finite");
  refuse_non_finite(particles, time_s);
  h5::H5Session session;
  io::replace_atomically(path, [&](const std::string& temp) {
    try {
      write_state(temp, particles, time_s, step, scene, extra_state);
    } catch (const h5::H5Failure& e) {
      throw InputError(path, "writing checkpoint: " + e.what);
    }
  });
}

Checkpoint read_checkpoint(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "checkpoint file does not exist");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a checkpoint file");
  if (fs::file_size(path, ec) == 0) throw InputError(path, "checkpoint file is empty (0 bytes)");
  h5::H5Session session;
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    h5::last_error();
    throw InputError(path, "not an HDF5 file (no HDF5 signature); expected a bedlab checkpoint");
  }
  Checkpoint c;
  try {
    Handle fapl = h5::file_access(false);
    Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl));
    if (!file.valid()) {
      std::string msg = h5::last_error();
      throw InputError(path, (msg.find("truncated") != std::string::npos ? "checkpoint file is truncated: "
                                                                         : "corrupt checkpoint file: ") + msg);
    }
    if (!h5::has_attr(file, "format"))
      throw InputError(path, "not a bedlab checkpoint: the HDF5 file has no root attribute 'format'");
    const std::string format = h5::read_attr_string(file, "format");
    if (format != kCheckpointFormat)
      throw InputError(path, "not a bedlab checkpoint: format is '" + format + "', expected '" + kCheckpointFormat + "'");
    const std::int64_t version = h5::has_attr(file, "format_version") ? h5::read_attr_int(file, "format_version") : -1;
    if (version != kCheckpointFormatVersion)
      throw InputError(path, "checkpoint format version " + std::to_string(version) +
                                 " is not supported (this build reads version " +
                                 std::to_string(kCheckpointFormatVersion) + ")");
    if (!h5::has_attr(file, "complete")) throw InputError(path, "checkpoint is incomplete (no 'complete' flag)");
    c.time_s = h5::read_attr_double(file, "time_s");
    c.step = h5::read_attr_int(file, "step");
    c.bedlab_version = h5::read_attr_string(file, "bedlab_version");
    try {
      c.scene = Json::parse(h5::read_attr_string(file, "scene_json"));
    } catch (const Json::exception&) {
      throw InputError(path, "checkpoint attribute 'scene_json' is not valid JSON");
    }
    const std::int64_t n_attr = h5::read_attr_int(file, "n_local");
    if (n_attr < 0) throw InputError(path, "checkpoint has a negative particle count");
    const auto n = static_cast<std::size_t>(n_attr);
    c.particles.resize(n);
    for (int k = 0; k < 5; ++k) {
      std::vector<hsize_t> dims;
      std::vector<double> v = h5::read_doubles(file, kVecNames[k], &dims);
      if (dims != std::vector<hsize_t>{n, 3})
        throw InputError(path, std::string("checkpoint dataset '") + kVecNames[k] + "' does not hold n_local x 3 values");
      auto& f = vec_field(c.particles, k);
      for (std::size_t i = 0; i < n; ++i) f[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    }
    for (int k = 0; k < 4; ++k) {
      std::vector<double> v = h5::read_doubles(file, kScalarNames[k]);
      if (v.size() != n)
        throw InputError(path, std::string("checkpoint dataset '") + kScalarNames[k] + "' does not hold n_local values");
      scalar_field(c.particles, k) = std::move(v);
    }
    c.particles.id = h5::read_ints(file, "id");
    if (c.particles.id.size() != n) throw InputError(path, "checkpoint dataset 'id' does not hold n_local values");
    Handle g(h5::check(H5Gopen2(file, "extra_state", H5P_DEFAULT), "open /extra_state"));
    for (const std::string& name : h5::link_names(g)) c.extra_state[decode_key(name)] = h5::read_doubles(g, name);
  } catch (const h5::H5Failure& e) {
    throw InputError(path, "corrupt checkpoint file: " + e.what);
  }
  return c;
}

}  // namespace bedlab
