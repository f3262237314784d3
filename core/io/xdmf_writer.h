// XDMF sidecar for a bedlab snapshot file, so ParaView (XDMF reader) opens the run:
// a temporal collection of the particle snapshots as Polyvertex grids (velocity,
// angular_velocity, diameter, id) and, for snapshots with a 3-D gas field, a temporal
// collection of 3DCoRectMesh grids with the field values as cell data. Heavy data stays in
// the .h5 file; the sidecar only points into it, so it is small and regenerated after each write.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "common/vec3.h"

namespace bedlab {

struct XdmfGasField {
  int nx = 0, ny = 0, nz = 0;  // cells
  Vec3 origin, spacing;        // m
  std::vector<std::string> names;
};

struct XdmfSnapshot {
  std::string group;           // e.g. "/snapshots/000003"
  double time_s = 0;
  std::size_t particles = 0;
  int real_bytes = 8, int_bytes = 8;  // particle arrays: 8 (exact storage) or 4 and 4 (compact)
  bool has_spin = true;               // angular_velocity stored (not in a compact recording)
  bool has_field = false;
  XdmfGasField field;
};

// The XML text; `h5_file_name` is written as given (use the name relative to the .xmf file).
std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots);

// Writes xdmf_document(...) to `xmf_path` atomically (temp + rename). Throws InputError.
void write_xdmf(const std::string& xmf_path, const std::string& h5_file_name,
                const std::vector<XdmfSnapshot>& snapshots);

// "run.h5" -> "run.xmf" (the sidecar's path for a snapshot file).
std::string xdmf_path_for(const std::string& h5_path);

}  // namespace bedlab
