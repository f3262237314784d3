// Running bedlab-cli (BEDLAB_CLI) under mpiexec (BEDLAB_MPIEXEC) and on one process from a test,
// and the small file helpers the CLI tests share.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../engine/cli_runner.h"

namespace bedlab::test {

// Open MPI refuses to run as root without these; --oversubscribe lets 2 ranks share 2 cores; shared
// memory without the single-copy (CMA) path, which containers without ptrace refuse.
inline const std::string kMpi = std::string(BEDLAB_MPIEXEC) +
                                " --oversubscribe --allow-run-as-root -x OMP_NUM_THREADS=1 -x OMPI_ALLOW_RUN_AS_ROOT=1 "
                                "-x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 -n ";
inline const std::string kMpiEnv =
    "OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none ";

inline CliResult mpi_cli(int np, const std::string& args) { return run_cli(args, kMpiEnv + kMpi + std::to_string(np) + " "); }
inline CliResult cli(const std::string& args) { return run_cli(args, kMpiEnv); }

inline std::filesystem::path temp_dir(const std::string& name) {
  std::filesystem::path d = std::filesystem::temp_directory_path() / ("bedlab-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bedlab::test
