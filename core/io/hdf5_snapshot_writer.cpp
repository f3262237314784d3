// SnapshotWriter: one snapshot per open/append/close of the run's HDF5 file (layout in
// hdf5_snapshots.h), then the XDMF sidecar is regenerated.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/errors.h"
#include "io/atomic_file.h"
#include "io/gas_fields_h5.h"
#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"

namespace bedlab {

using h5::Handle;

struct SnapshotWriter::Arrays {
  std::vector<double> pos, vel, omega, diameter;  // 3n, 3n, 3n, n
  std::vector<std::int64_t> id;                   // n
};

namespace {

// A reader of the running file (h5dump, h5py, ParaView) holds HDF5's shared file lock while it reads,
// and the writer's exclusive open fails for that long: retry for up to ~10 s before giving up.
hid_t open_for_append(const std::string& path, hid_t fapl) {
  for (int attempt = 0;; ++attempt) {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
    if (f >= 0 || attempt == 100) return f;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

std::string group_name(std::int64_t number) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06lld", static_cast<long long>(number));
  return buf;
}

std::string diagnostics_json(const std::map<std::string, double>& d) {
  Json j = Json::object();
  for (const auto& [k, v] : d) j[k] = v;  // non-finite values become null
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void check_frame_sizes(const Frame& f) {
  const std::size_t n = f.count();
  if (f.pos.size() != 3 * n || f.vel.size() != 3 * n || f.omega.size() != 3 * n || f.id.size() != n)
    throw std::invalid_argument("SnapshotWriter: Frame arrays disagree (pos/vel/omega need 3n, id n, n = " +
                                std::to_string(n) + " diameters)");
}

}  // namespace

SnapshotWriter::SnapshotWriter(std::string path, const Json& scene_json, const Json& run_metadata)
    : SnapshotWriter(std::move(path), scene_json, run_metadata, Options{}) {}

SnapshotWriter::SnapshotWriter(std::string path, const Json& scene_json, const Json& run_metadata, Options options)
    : path_(std::move(path)), options_(options) {
  if (options_.append && options_.compact)
    throw std::invalid_argument("SnapshotWriter: a compact recording is written whole, not appended to");
  if (options_.append) {
    if (SnapshotReader damaged(path_); damaged.salvaged()) rebuild_from(damaged);
    SnapshotReader existing(path_);  // validates format and version, indexes complete snapshots
    if (existing.salvaged())
      throw InputError(path_, "cannot append to a damaged snapshot file (" + existing.salvage_note() +
                                  "); start a new output file");
    h5::H5Session session;
    try {
      Handle fapl = h5::file_access(true);
      Handle file(h5::check(H5Fopen(path_.c_str(), H5F_ACC_RDWR, fapl), "cannot open for appending"));
      Handle snaps(h5::check(H5Gopen2(file, "snapshots", H5P_DEFAULT), "open /snapshots"));
      std::set<std::string> keep;
      for (const XdmfSnapshot& s : existing.index())
        if (s.time_s <= options_.drop_after_time_s) {
          keep.insert(s.group.substr(s.group.rfind('/') + 1));
          index_.push_back(s);
        }
      for (const std::string& name : h5::link_names(snaps)) {
        if (keep.count(name)) {
          next_number_ = std::max<std::int64_t>(next_number_, std::stoll(name) + 1);
        } else {
          h5::check(H5Ldelete(snaps, name.c_str(), H5P_DEFAULT), "remove snapshot " + name);
        }
      }
      snaps.reset();
      h5::close_file(file, "close");
    } catch (const h5::H5Failure& e) {
      throw InputError(path_, e.what);
    }
  } else {
    h5::H5Session session;
    try {
      Handle fapl = h5::file_access(true);
      Handle file(h5::check(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "cannot create HDF5 file"));
      h5::write_attr(file, "format", std::string(kSnapshotFormat));
      h5::write_attr(file, "format_version", kSnapshotFormatVersion);
      h5::write_attr(file, "bedlab_version", std::string(kBedlabVersion));
      h5::write_attr(file, "scene_json", scene_json.dump(-1, ' ', false, Json::error_handler_t::replace));
      h5::write_attr(file, "metadata", run_metadata.dump(-1, ' ', false, Json::error_handler_t::replace));
      // Links kept compact in one object header sized up front for 2048 snapshots: appending
      // then rewrites that header in place and never moves it to the file's tail, so a
      // truncated tail loses only the latest snapshots, not the list of all of them.
      Handle gcpl(h5::check(H5Pcreate(H5P_GROUP_CREATE), "group properties"));
      h5::check(H5Pset_link_phase_change(gcpl, 65535, 65534), "compact link storage");
      h5::check(H5Pset_est_link_info(gcpl, 2048, 6), "link space estimate");
      Handle snaps(h5::check(H5Gcreate2(file, "snapshots", H5P_DEFAULT, gcpl, H5P_DEFAULT), "create /snapshots"));
      snaps.reset();
      h5::close_file(file, "close");
    } catch (const h5::H5Failure& e) {
      throw InputError(path_, e.what);
    }
  }
  if (options_.xdmf) write_xdmf(xdmf_path(), std::filesystem::path(path_).filename().string(), index_);
}

void SnapshotWriter::rebuild_from(const SnapshotReader& damaged) {
  // A run killed inside a write can leave the file truncated or its snapshot list torn; the
  // reader then offers the snapshots that still checksum. Copy those (up to the drop time) into
  // a fresh file and put it in place atomically: the particle arrays are the stored float64
  // values, gas fields float32 as stored, so nothing that was readable is changed or lost.
  const std::string temp = path_ + ".rebuild";
  {
    Options o;
    o.xdmf = false;
    SnapshotWriter fresh(temp, damaged.scene_json(), damaged.run_metadata(), o);
    for (std::size_t i = 0; i < damaged.count(); ++i) {
      const Frame f = damaged.frame(i);
      if (f.time_s > options_.drop_after_time_s) continue;
      fresh.write(damaged.particles(i, 1.0), f.time_s, f.step, f);  // density: unused here
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path_, ec);
  if (ec) throw InputError(path_, "cannot replace the damaged snapshot file: " + ec.message());
  note_ = "the snapshot file was damaged (" + damaged.salvage_note() + "); rebuilt from its " +
          std::to_string(damaged.count()) + " readable snapshots";
}

std::string SnapshotWriter::xdmf_path() const { return options_.xdmf ? xdmf_path_for(path_) : std::string(); }

void SnapshotWriter::write(const Frame& frame) {
  check_frame_sizes(frame);
  Arrays a;
  a.pos.assign(frame.pos.begin(), frame.pos.end());
  a.vel.assign(frame.vel.begin(), frame.vel.end());
  a.omega.assign(frame.omega.begin(), frame.omega.end());
  a.diameter.assign(frame.diameter.begin(), frame.diameter.end());
  a.id = frame.id;
  append(frame, a, "float");
}

void SnapshotWriter::write(const Particles& p, double time_s, std::int64_t step, const Frame& context) {
  const std::size_t n = p.n_local;
  if (p.vel.size() < n || p.omega.size() < n || p.radius.size() < n || p.id.size() < n || p.pos.size() < n)
    throw std::invalid_argument("SnapshotWriter: Particles arrays shorter than n_local");
  Arrays a;
  a.pos.resize(3 * n);
  a.vel.resize(3 * n);
  a.omega.resize(3 * n);
  a.diameter.resize(n);
  a.id.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      a.pos[3 * i + c] = p.pos[i][c];
      a.vel[3 * i + c] = p.vel[i][c];
      a.omega[3 * i + c] = p.omega[i][c];
    }
    a.diameter[i] = 2.0 * p.radius[i];  // exact in binary floating point
  }
  Frame meta;
  meta.time_s = time_s;
  meta.step = step;
  meta.inlet_velocity_m_per_s = context.inlet_velocity_m_per_s;
  meta.method = context.method;
  meta.box = context.box;
  meta.diagnostics = context.diagnostics;
  meta.slice = context.slice;
  meta.field = context.field;
  append(meta, a, "double");
}

void SnapshotWriter::append(const Frame& meta, const Arrays& a, const char* precision) {
  const std::string name = group_name(next_number_++);  // never reused, even if this write fails
  XdmfSnapshot entry;
  entry.group = "/snapshots/" + name;
  entry.time_s = meta.time_s;
  entry.particles = a.diameter.size();
  {
    h5::H5Session session;
    try {
      Handle fapl = h5::file_access(true);
      Handle file(h5::check(open_for_append(path_, fapl), "cannot open for writing"));
      Handle g(h5::check(H5Gcreate2(file, entry.group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         "create group " + entry.group));
      h5::write_attr(g, "time_s", meta.time_s);
      h5::write_attr(g, "step", std::int64_t{meta.step});
      h5::write_attr(g, "inlet_velocity_m_per_s", meta.inlet_velocity_m_per_s);
      h5::write_attr(g, "method", meta.method);
      h5::write_attr(g, "box", std::vector<double>{meta.box.x, meta.box.y, meta.box.z});
      h5::write_attr(g, "diagnostics", diagnostics_json(meta.diagnostics));
      const h5::Storage storage = options_.compact ? h5::Storage::compact : h5::Storage::exact;
      h5::write_attr(g, "precision", std::string(options_.compact ? "float32 (compact recording)" : precision));
      const hsize_t n = a.diameter.size();
      h5::write_dataset(g, "position", {n, 3}, a.pos.data(), storage);
      h5::write_dataset(g, "velocity", {n, 3}, a.vel.data(), storage);
      if (!options_.compact) h5::write_dataset(g, "angular_velocity", {n, 3}, a.omega.data(), storage);
      h5::write_dataset(g, "diameter", {n}, a.diameter.data(), storage);
      h5::write_dataset(g, "id", {n}, a.id.data(), storage);
      if (options_.compact) {
        entry.real_bytes = entry.int_bytes = 4;
        entry.has_spin = false;
      }
      if (meta.field) {
        h5::write_gas_field(g, *meta.field, storage);
        entry.has_field = true;
        entry.field = {meta.field->nx, meta.field->ny, meta.field->nz, meta.field->origin, meta.field->spacing, {}};
        for (const auto& kv : meta.field->values) entry.field.names.push_back(kv.first);
      }
      if (meta.slice) h5::write_gas_slice(g, *meta.slice, storage);
      // Last: the reader only offers snapshots that carry this flag.
      h5::write_attr(g, "complete", std::int64_t{1});
      g.reset();
      h5::close_file(file, "close (flush)");
    } catch (const h5::H5Failure& e) {
      throw InputError(path_, "writing snapshot " + name + ": " + e.what);
    }
  }
  io::fsync_path(path_);  // survive a power cut too, not only a killed process
  index_.push_back(entry);
  if (options_.xdmf) write_xdmf(xdmf_path(), std::filesystem::path(path_).filename().string(), index_);
}

}  // namespace bedlab
