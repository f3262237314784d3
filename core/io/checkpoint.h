// Checkpoints: the complete double-precision state of a run, for `bedlab-cli resume` and for
// keeping the last good state when the NaN watchdog stops a run.
//
// One HDF5 file (format "bedlab-checkpoint", version 1), written atomically: a temp file in
// the same directory, fsync, rename over the old checkpoint, fsync of the directory. A crash
// or a failed write at any moment leaves the previous checkpoint intact; a reader never sees
// a partial one. Layout: root attrs format, format_version, bedlab_version, time_s, step,
// n_local, scene_json, complete; datasets position, velocity, angular_velocity, force, torque
// (n x 3), radius, mass, inv_mass, inv_inertia (n), id (n, int64); /extra_state/<key> (1-D),
// the key with '%' and '/' escaped as %25 and %2F (effect keys are "<effect>/<array>").
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/particles.h"
#include "scene/fields.h"

namespace bedlab {

inline constexpr const char* kCheckpointFormat = "bedlab-checkpoint";
inline constexpr std::int64_t kCheckpointFormatVersion = 1;

// Arrays an effect saves to resume bitwise (contact history, gas fields...), by key.
// Keys: non-empty (any characters). The owning effect defines the meaning and the ordering.
using ExtraState = std::map<std::string, std::vector<double>>;

struct Checkpoint {
  Particles particles;  // every field, bitwise as written (force/torque included)
  double time_s = 0;
  std::int64_t step = 0;
  Json scene;           // the resolved scene JSON of the run
  ExtraState extra_state;
  std::string bedlab_version;
};

// Writes the local particles [0, n_local). Throws NumericalError if any particle value is
// not finite (a checkpoint of a blown-up state must never replace the last good one),
// std::invalid_argument for an empty extra_state key or inconsistent arrays, InputError naming
// the path for I/O failures. On any throw the file at `path` is unchanged.
void write_checkpoint(const std::string& path, const Particles& particles, double time_s, std::int64_t step,
                      const Json& scene, const ExtraState& extra_state = {});

// Throws InputError naming the file and the problem (missing, not HDF5, another format or
// version, corrupt or truncated).
Checkpoint read_checkpoint(const std::string& path);

}  // namespace bedlab
