// SnapshotReader: validates and indexes a bedlab snapshot file; reads snapshots on demand.
// Every failure becomes an InputError naming the file and what is wrong. A truncated file
// (a run killed while the OS still held part of it, a partial copy) is salvaged: the file is
// read into memory, padded with zeros to the size its superblock records, and every snapshot
// is verified (metadata and Fletcher-32 checksums); the ones that fail are dropped.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "io/gas_fields_h5.h"
#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"
#include "io/snapshot_salvage.h"

namespace bedlab {

using h5::Handle;
namespace fs = std::filesystem;

struct SnapshotReader::State {
  Frame meta;  // everything but the particle arrays
  std::vector<double> pos, vel, omega, diameter;
  std::vector<std::int64_t> id;
};

namespace {

constexpr std::uint64_t kMaxSalvageBytes = 8ull << 30;

Handle open_file(const std::string& path, const std::vector<unsigned char>& image) {
  if (image.empty()) {
    Handle fapl = h5::file_access(false);
    return Handle(h5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), "cannot open HDF5 file"));
  }
  Handle fapl(h5::check(H5Pcreate(H5P_FILE_ACCESS), "file access properties"));
  h5::check(H5Pset_fapl_core(fapl, 1 << 20, false), "in-memory driver");
  h5::check(H5Pset_file_image(fapl, const_cast<unsigned char*>(image.data()), image.size()), "file image");
  // The core driver refuses an image under the name of a file that exists on disk.
  const std::string name = "in-memory salvage copy of " + path;
  return Handle(h5::check(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl), "cannot open the salvaged file"));
}

// End-of-file address recorded in the superblock (0 if it cannot be read).
std::uint64_t recorded_size(const std::vector<unsigned char>& head) {
  if (head.size() < 48 || std::memcmp(head.data(), "\x89HDF\r\n\x1a\n", 8) != 0) return 0;
  const unsigned version = head[8];
  std::size_t offsets = 0, at = 0;
  if (version >= 2) {
    offsets = head[9];
    at = 12 + 2 * offsets;  // base address, extension address, then end-of-file address
  } else {
    offsets = head[13];
    at = (version == 0 ? 24 : 28) + 2 * offsets;
  }
  if (offsets == 0 || offsets > 8 || at + offsets > head.size()) return 0;
  std::uint64_t v = 0;
  for (std::size_t b = 0; b < offsets; ++b) v |= std::uint64_t(head[at + b]) << (8 * b);
  return v;
}

std::vector<unsigned char> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

std::int64_t group_number(const std::string& name) {
  if (name.empty() || !std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
  return std::stoll(name);
}

void expect_shape(const std::vector<hsize_t>& dims, const std::vector<hsize_t>& want, const std::string& what) {
  if (dims == want) return;
  std::string got, exp;
  for (std::size_t i = 0; i < dims.size(); ++i) got += (i ? " x " : "") + std::to_string(dims[i]);
  for (std::size_t i = 0; i < want.size(); ++i) exp += (i ? " x " : "") + std::to_string(want[i]);
  h5::fail("dataset '" + what + "' has shape " + got + ", expected " + exp);
}

XdmfSnapshot index_entry(hid_t g, const std::string& group) {
  if (!h5::has_attr(g, "complete")) h5::fail("incomplete (the run stopped while writing it)");
  XdmfSnapshot e;
  e.group = group;
  e.time_s = h5::read_attr_double(g, "time_s");
  std::vector<hsize_t> d = h5::dataset_dims(g, "diameter");
  if (d.size() != 1) h5::fail("dataset 'diameter' is not 1-D");
  e.particles = d[0];
  e.real_bytes = h5::dataset_type_bytes(g, "diameter");  // 4 in a compact recording
  e.int_bytes = h5::dataset_type_bytes(g, "id");
  e.has_spin = h5::has_link(g, "angular_velocity");
  if (h5::has_link(g, "gas")) {
    Handle gas(h5::check(H5Gopen2(g, "gas", H5P_DEFAULT), "open group 'gas'"));
    e.has_field = true;
    e.field.nx = static_cast<int>(h5::read_attr_int(gas, "nx"));
    e.field.ny = static_cast<int>(h5::read_attr_int(gas, "ny"));
    e.field.nz = static_cast<int>(h5::read_attr_int(gas, "nz"));
    std::vector<double> o = h5::read_attr_doubles(gas, "origin"), s = h5::read_attr_doubles(gas, "spacing");
    if (o.size() != 3 || s.size() != 3) h5::fail("gas origin/spacing must hold 3 numbers");
    e.field.origin = {o[0], o[1], o[2]};
    e.field.spacing = {s[0], s[1], s[2]};
    e.field.names = h5::link_names(gas);
  }
  return e;
}

Json parse_json_attr(hid_t file, const char* name, const std::string& path) {
  std::string text = h5::read_attr_string(file, name);
  try {
    return text.empty() ? Json::object() : Json::parse(text);
  } catch (const Json::exception&) {
    throw InputError(path, std::string("attribute '") + name + "' is not valid JSON");
  }
}

}  // namespace

// Reads one snapshot group (throws h5::H5Failure).
static void read_snapshot(hid_t g, Frame& meta, std::vector<double>& pos, std::vector<double>& vel,
                          std::vector<double>& omega, std::vector<double>& diameter, std::vector<std::int64_t>& id) {
  meta.time_s = h5::read_attr_double(g, "time_s");
  meta.step = h5::read_attr_int(g, "step");
  meta.inlet_velocity_m_per_s = h5::read_attr_double(g, "inlet_velocity_m_per_s");
  meta.method = h5::read_attr_string(g, "method");
  std::vector<double> box = h5::read_attr_doubles(g, "box");
  if (box.size() != 3) h5::fail("attribute 'box' must hold 3 numbers");
  meta.box = {box[0], box[1], box[2]};
  try {
    Json diag = Json::parse(h5::read_attr_string(g, "diagnostics"));
    for (auto it = diag.begin(); it != diag.end(); ++it)
      meta.diagnostics[it.key()] = it->is_number() ? it->get<double>() : std::nan("");
  } catch (const Json::exception&) {
    h5::fail("attribute 'diagnostics' is not a JSON object of numbers");
  }
  std::vector<hsize_t> dims;
  diameter = h5::read_doubles(g, "diameter", &dims);
  const hsize_t n = diameter.size();
  expect_shape(dims, {n}, "diameter");
  pos = h5::read_doubles(g, "position", &dims);
  expect_shape(dims, {n, 3}, "position");
  vel = h5::read_doubles(g, "velocity", &dims);
  expect_shape(dims, {n, 3}, "velocity");
  if (h5::has_link(g, "angular_velocity")) {
    omega = h5::read_doubles(g, "angular_velocity", &dims);
    expect_shape(dims, {n, 3}, "angular_velocity");
  } else {
    omega.assign(3 * n, 0.0);  // a compact recording stores no spins
  }
  id = h5::read_ints(g, "id", &dims);
  expect_shape(dims, {n}, "id");
  meta.field = h5::read_gas_field(g);
  meta.slice = h5::read_gas_slice(g);
}

SnapshotReader::SnapshotReader(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (!fs::exists(path_, ec)) throw InputError(path_, "file does not exist");
  if (fs::is_directory(path_, ec)) throw InputError(path_, "is a directory, not a snapshot file");
  const std::uintmax_t size = fs::file_size(path_, ec);
  if (ec) throw InputError(path_, "cannot read file: " + ec.message());
  if (size == 0) throw InputError(path_, "file is empty (0 bytes), not an HDF5 snapshot file");

  h5::H5Session session;
  if (H5Fis_hdf5(path_.c_str()) <= 0) {
    h5::last_error();
    throw InputError(path_, "not an HDF5 file (no HDF5 signature); expected a bedlab snapshot file");
  }
  Handle file;
  try {
    file = open_file(path_, image_);
  } catch (const h5::H5Failure& e) {
    std::vector<unsigned char> bytes = read_all(path_);
    const std::uint64_t recorded = recorded_size(bytes);
    if (e.what.find("truncated") == std::string::npos || recorded <= bytes.size() || recorded > kMaxSalvageBytes)
      throw InputError(path_, "corrupt HDF5 file: " + e.what);
    salvage_note_ = "file is truncated (" + std::to_string(bytes.size()) + " of " + std::to_string(recorded) +
                    " bytes)";
    bytes.resize(recorded, 0);
    image_ = std::move(bytes);
    try {
      file = open_file(path_, image_);
    } catch (const h5::H5Failure& e2) {
      throw InputError(path_, salvage_note_ + " and cannot be salvaged: " + e2.what);
    }
  }
  const std::string damaged = salvage_note_.empty() ? "" : " (" + salvage_note_ + ")";
  try {
    if (!h5::has_attr(file, "format"))
      throw InputError(path_, "not a bedlab snapshot file: the HDF5 file has no root attribute 'format'" + damaged);
    const std::string format = h5::read_attr_string(file, "format");
    if (format != kSnapshotFormat)
      throw InputError(path_, "not a bedlab snapshot file: format is '" + format + "', expected '" +
                                  kSnapshotFormat + "'");
    if (!h5::has_attr(file, "format_version"))
      throw InputError(path_, "bedlab snapshot file without root attribute 'format_version'");
    const std::int64_t version = h5::read_attr_int(file, "format_version");
    if (version != kSnapshotFormatVersion)
      throw InputError(path_, "snapshot format version " + std::to_string(version) +
                                  " is not supported (this build reads version " +
                                  std::to_string(kSnapshotFormatVersion) + ")");
    bedlab_version_ = h5::has_attr(file, "bedlab_version") ? h5::read_attr_string(file, "bedlab_version") : "";
    scene_json_ = parse_json_attr(file, "scene_json", path_);
    metadata_ = h5::has_attr(file, "metadata") ? parse_json_attr(file, "metadata", path_) : Json::object();
    if (!h5::has_link(file, "snapshots")) throw InputError(path_, "bedlab snapshot file without group /snapshots");
    std::vector<std::string> names, dropped;
    std::string list_error;
    try {
      Handle snaps(h5::check(H5Gopen2(file, "snapshots", H5P_DEFAULT), "open /snapshots"));
      names = h5::link_names(snaps);
    } catch (const h5::H5Failure& f) {
      list_error = f.what;
    }
    if (list_error.empty()) {
      std::sort(names.begin(), names.end(),
                [](const std::string& a, const std::string& b) { return group_number(a) < group_number(b); });
      for (const std::string& name : names) {
        const std::string group = "/snapshots/" + name;
        try {
          Handle g(h5::check(H5Gopen2(file, group.c_str(), H5P_DEFAULT), "open group"));
          XdmfSnapshot e = index_entry(g, group);
          if (!image_.empty()) {  // salvage: read everything once, so checksums are verified
            State s;
            read_snapshot(g, s.meta, s.pos, s.vel, s.omega, s.diameter, s.id);
          }
          index_.push_back(std::move(e));
        } catch (const h5::H5Failure& f) {
          dropped.push_back(name + ": " + f.what);
        }
      }
    } else {
      recover_by_scanning(file, list_error);
    }
    if (!dropped.empty()) {
      std::string list;
      for (const std::string& d : dropped) list += (list.empty() ? "" : "; ") + d;
      salvage_note_ += (salvage_note_.empty() ? "" : "; ") + std::to_string(dropped.size()) +
                       " damaged snapshot(s) dropped [" + list + "]";
    }
    if (!image_.empty() && index_.empty())
      throw InputError(path_, salvage_note_ + "; no snapshot survived");
  } catch (const h5::H5Failure& e) {
    throw InputError(path_, "corrupt bedlab snapshot file" + damaged + ": " + e.what);
  }
}

// The /snapshots link list is unreadable (its header torn by a kill mid-rewrite): find the
// complete snapshot groups by address. In file order a later snapshot supersedes earlier
// ones at the same or a later time (left behind by a resumed run that rewrote them).
void SnapshotReader::recover_by_scanning(hid_t file, const std::string& list_error) {
  std::vector<unsigned char> bytes = image_.empty() ? read_all(path_) : image_;
  std::vector<std::pair<XdmfSnapshot, haddr_t>> found;
  h5::scan_for_groups(file, bytes, [&](hid_t g) {
    if (!h5::has_attr(g, "complete") || !h5::has_attr(g, "time_s") || !h5::has_link(g, "diameter")) return false;
    State s;
    read_snapshot(g, s.meta, s.pos, s.vel, s.omega, s.diameter, s.id);  // verifies the checksums
    H5O_info_t info;
    h5::check(H5Oget_info2(g, &info, H5O_INFO_BASIC), "object info");
    XdmfSnapshot e = index_entry(g, "(group recovered at byte " + std::to_string(info.addr) + ")");
    while (!found.empty() && found.back().first.time_s >= e.time_s) found.pop_back();
    found.emplace_back(std::move(e), info.addr);
    return true;
  });
  for (auto& [e, addr] : found) {
    index_.push_back(std::move(e));
    addresses_.push_back(addr);
  }
  salvage_note_ += (salvage_note_.empty() ? "" : "; ") + std::string("the snapshot list is damaged (") + list_error +
                   "); " + std::to_string(index_.size()) + " snapshot(s) recovered by scanning the file";
  if (index_.empty()) throw InputError(path_, salvage_note_ + "; none could be recovered");
}

std::vector<double> SnapshotReader::times() const {
  std::vector<double> t;
  t.reserve(index_.size());
  for (const XdmfSnapshot& e : index_) t.push_back(e.time_s);
  return t;
}

std::size_t SnapshotReader::index_at_time(double t) const {
  if (index_.empty()) throw InputError(path_, "the file holds no snapshot");
  std::size_t best = 0;
  for (std::size_t i = 1; i < index_.size(); ++i)
    if (std::abs(index_[i].time_s - t) < std::abs(index_[best].time_s - t)) best = i;
  return best;
}

SnapshotReader::State SnapshotReader::read_state(std::size_t i) const {
  if (i >= index_.size())
    throw InputError(path_, "snapshot index " + std::to_string(i) + " out of range (the file holds " +
                                std::to_string(index_.size()) + ")");
  h5::H5Session session;
  State s;
  try {
    Handle file = open_file(path_, image_);
    Handle g(addresses_.empty() ? H5Gopen2(file, index_[i].group.c_str(), H5P_DEFAULT)
                                : H5Oopen_by_addr(file, static_cast<haddr_t>(addresses_[i])));
    if (!g.valid()) h5::fail("open group");
    read_snapshot(g, s.meta, s.pos, s.vel, s.omega, s.diameter, s.id);
    g.reset();
    h5::close_file(file, "close");
  } catch (const h5::H5Failure& e) {
    throw InputError(path_, "snapshot " + index_[i].group + " is corrupt: " + e.what);
  }
  return s;
}

Frame SnapshotReader::frame(std::size_t i) const {
  State s = read_state(i);
  Frame f = std::move(s.meta);
  f.pos.assign(s.pos.begin(), s.pos.end());
  f.vel.assign(s.vel.begin(), s.vel.end());
  f.omega.assign(s.omega.begin(), s.omega.end());
  f.diameter.assign(s.diameter.begin(), s.diameter.end());
  f.id = std::move(s.id);
  return f;
}

Particles SnapshotReader::particles(std::size_t i, double density_kg_per_m3) const {
  if (!(density_kg_per_m3 > 0) || !std::isfinite(density_kg_per_m3))
    throw InputError("particles.density_kg_per_m3", "density must be finite and > 0 kg/m^3 to restore masses");
  State s = read_state(i);
  Particles p;
  const std::size_t n = s.diameter.size();
  p.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.pos[k] = {s.pos[3 * k], s.pos[3 * k + 1], s.pos[3 * k + 2]};
    p.vel[k] = {s.vel[3 * k], s.vel[3 * k + 1], s.vel[3 * k + 2]};
    p.omega[k] = {s.omega[3 * k], s.omega[3 * k + 1], s.omega[3 * k + 2]};
    if (!(s.diameter[k] > 0))
      throw InputError(path_, "snapshot " + index_[i].group + ": particle " + std::to_string(k) +
                                  " has a non-positive diameter");
    p.set_sphere(k, s.diameter[k], density_kg_per_m3);
    p.id[k] = s.id[k];
  }
  return p;
}

}  // namespace bedlab
