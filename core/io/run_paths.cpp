#include "io/run_paths.h"

#include <filesystem>

#include "common/errors.h"

namespace bedlab {

std::string run_snapshots_file(const std::string& path, const std::string& field) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    const fs::path f = fs::path(path) / "snapshots.h5";
    if (!fs::exists(f)) throw InputError(field, "\"" + path + "\" is a folder without snapshots.h5 (not a run directory)");
    return f.string();
  }
  if (!fs::exists(path)) throw InputError(field, "\"" + path + "\" does not exist (give a run directory or its snapshots.h5)");
  return path;
}

std::string run_directory(const std::string& snapshots_file) {
  const auto p = std::filesystem::path(snapshots_file).parent_path();
  return p.empty() ? "." : p.string();
}

}  // namespace bedlab
