// A compact recording of a saved run: the snapshots a replay needs (particles, and the gas slice
// coarsened to a block mean), stored float32 / int32 with shuffle + deflate, in the same snapshot
// format, so the GUI, `bedlab-cli render` / `movie` and ParaView (its XDMF sidecar) open it like
// any run. What ships in resources/recordings/ is made this way (`bedlab-cli export`).
#pragma once
#include <cstdint>
#include <limits>
#include <string>

#include "model/frame.h"

namespace bedlab {

struct RecordingOptions {
  double every_s = 0;   // keep a snapshot at least this far after the last kept one (0: every one)
  double from_s = 0;    // keep snapshots with from_s <= t <= to_s
  double to_s = std::numeric_limits<double>::infinity();
  int slice_stride = 1; // the gas slice as means over stride x stride blocks (1: as stored)
  bool keep_field = false;  // also keep the whole 3-D gas field (large: off by default)
};

struct RecordingResult {
  std::size_t snapshots = 0;
  std::uintmax_t source_bytes = 0, bytes = 0;
};

// The slice as the means over `stride` x `stride` blocks of cells (a partial block at the
// high edge is dropped): same origin, stride times the spacing. stride 1 returns it unchanged.
// Throws std::invalid_argument for stride < 1 or a stride larger than the slice.
GasSlice coarsened_slice(const GasSlice& slice, int stride);

// Reads `source` (a snapshot file), writes `out` (+ its .xmf) atomically: an existing `out` is
// replaced only once the new one is complete. Throws InputError naming the file or the option
// (`--slice-stride`, `--from` / `--to` selecting no snapshot).
RecordingResult write_recording(const std::string& source, const std::string& out, const RecordingOptions& options);

}  // namespace bedlab
