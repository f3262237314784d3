// Run output: one HDF5 file per run holding every snapshot, plus an XDMF sidecar (FILE.xmf)
// so ParaView opens it. Reading it back restores a run or seeds a later scene's packing.
//
// Layout (format "bedlab-snapshots", version 1; HDF5 1.8-compatible file format):
//   /                   attrs format, format_version, bedlab_version, scene_json (string),
//                             metadata (JSON string)
//   /snapshots/NNNNNN   attrs time_s, step, inlet_velocity_m_per_s, method, box (3 doubles, m),
//                             diagnostics (JSON object string), precision ("double" | "float"),
//                             complete (1, written last)
//       position, velocity, angular_velocity   n x 3 float64 (m, m/s, rad/s)
//       diameter n float64 (m), id n int64
//       gas/<name>          nz x ny x nx float32, attrs origin, spacing (m); group attrs the same
//                           plus nx, ny, nz (cell (i,j,k) as in GasField3D)
//       gas_slice/<name>    nv x nu float32; group attrs = the GasSlice geometry
// A compact recording (Options::compact, io/recording.h) has the same layout with float32 /
// int32 arrays, bit-rounded and deflated, precision "float32 (compact recording)", and no
// angular_velocity (read back as zeros).
// Every dataset carries a Fletcher-32 checksum; metadata is checksummed by HDF5.
//
// Crash safety: each write() opens the file, appends one snapshot and closes it, so a run
// killed between writes leaves every earlier snapshot readable. A snapshot torn by a crash
// inside write() has no `complete` flag and is skipped by the reader; a truncated file is
// salvaged (the snapshots that still checksum are kept, see SnapshotReader::salvaged()); if
// the kill tore the /snapshots header HDF5 was rewriting, the reader finds the earlier
// snapshot groups by scanning the file (they are never modified after their own write).
//
// Threads: calls are serialised on one process-wide HDF5 lock; neither class keeps the file
// open between calls, so a view may read while the solver writes.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "model/particles.h"
#include "model/frame.h"
#include "io/xdmf_writer.h"
#include "scene/fields.h"

namespace bedlab {

inline constexpr const char* kSnapshotFormat = "bedlab-snapshots";
inline constexpr std::int64_t kSnapshotFormatVersion = 1;
// Written into every file; the build's project version (CMake's PROJECT_VERSION).
#ifdef BEDLAB_VERSION
inline constexpr const char* kBedlabVersion = BEDLAB_VERSION;
#else
inline constexpr const char* kBedlabVersion = "0.1";
#endif

class SnapshotReader;

class SnapshotWriter {
 public:
  struct Options {
    // false: create the file (an existing one is replaced). true: continue an existing bedlab
    // snapshot file (resume), keeping its scene and metadata attributes.
    bool append = false;
    // append only: snapshots with time_s > this are removed first (a resumed run rewrites them).
    // A damaged file (truncated or torn by a kill) is first rebuilt from its readable snapshots.
    double drop_after_time_s = std::numeric_limits<double>::infinity();
    bool xdmf = true;  // regenerate FILE.xmf after every write
    // Store every array as float32 / int32, shuffled and deflated (h5::Storage::compact), and no
    // angular velocities (the views do not draw them; a reader gets zeros): a recording to ship,
    // not a run's own output (whose particle state is float64 for restarts).
    bool compact = false;
  };

  // Throws InputError naming the path (cannot create, or append to a non-bedlab file).
  SnapshotWriter(std::string path, const Json& scene_json, const Json& run_metadata);
  SnapshotWriter(std::string path, const Json& scene_json, const Json& run_metadata, Options options);

  // Appends one snapshot (particle arrays of the Frame, stored as float64).
  void write(const Frame& frame);
  // Appends one snapshot from the double-precision state (local particles [0, n_local)); the
  // restart path uses this. `context` supplies method, box, inlet velocity, diagnostics and
  // gas fields; its particle arrays, time and step are ignored.
  void write(const Particles& particles, double time_s, std::int64_t step, const Frame& context = Frame{});

  std::size_t count() const { return index_.size(); }
  const std::string& path() const { return path_; }
  std::string xdmf_path() const;  // FILE.xmf next to FILE.h5 ("" when Options::xdmf is off)
  // append only: non-empty when the existing file was damaged (a run killed mid-write) and was
  // rebuilt from its readable snapshots before appending; says what was dropped.
  const std::string& note() const { return note_; }

 private:
  struct Arrays;
  void rebuild_from(const SnapshotReader& damaged);
  std::string note_;
  void append(const Frame& meta, const Arrays& arrays, const char* precision);
  std::string path_;
  Options options_;
  std::vector<XdmfSnapshot> index_;
  std::int64_t next_number_ = 0;
};

class SnapshotReader {
 public:
  // Opens and indexes the file. Throws InputError naming the file and the problem: missing,
  // not HDF5, not a bedlab snapshot file, unsupported format version, corrupt beyond salvage.
  explicit SnapshotReader(std::string path);

  std::size_t count() const { return index_.size(); }
  std::vector<double> times() const;
  Frame frame(std::size_t i) const;
  // The snapshot whose time is closest to t (the earlier one on a tie). Throws if count() == 0.
  std::size_t index_at_time(double t) const;
  // The double-precision state of snapshot i: pos, vel, omega, radius, id, and mass/inertia
  // from the given density (kg/m^3, > 0). Forces are zero, n_local = size().
  Particles particles(std::size_t i, double density_kg_per_m3) const;

  Json scene_json() const { return scene_json_; }
  Json run_metadata() const { return metadata_; }
  const std::string& bedlab_version() const { return bedlab_version_; }
  const std::string& path() const { return path_; }
  // True when the file was truncated or torn and only the snapshots that read back with valid
  // checksums are offered (a crashed run); the message says what was dropped.
  bool salvaged() const { return !salvage_note_.empty(); }
  const std::string& salvage_note() const { return salvage_note_; }
  // Group name, time, particle count and gas-field layout per snapshot (for the XDMF sidecar).
  const std::vector<XdmfSnapshot>& index() const { return index_; }

 private:
  struct State;
  State read_state(std::size_t i) const;
  void recover_by_scanning(std::int64_t file_id, const std::string& list_error);  // file_id: an hid_t
  std::string path_;
  Json scene_json_, metadata_;
  std::string bedlab_version_;
  std::string salvage_note_;
  std::vector<unsigned char> image_;  // salvage only: the file, padded to its recorded size
  std::vector<XdmfSnapshot> index_;
  std::vector<std::uint64_t> addresses_;  // salvage only: snapshots found by scanning, by address
};

}  // namespace bedlab
