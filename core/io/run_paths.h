// Where a saved run's files are: a run directory (bedlab-cli run --out DIR) or its snapshots file.
#pragma once
#include <string>

namespace bedlab {

// DIR -> DIR/snapshots.h5; FILE.h5 -> itself. Throws InputError(field) naming the path
// when neither exists.
std::string run_snapshots_file(const std::string& path, const std::string& field = "RUN");
// The directory a run's outputs go to (the folder holding its snapshots file).
std::string run_directory(const std::string& snapshots_file);

}  // namespace bedlab
