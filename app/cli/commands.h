// The subcommands of bedlab-cli. Each returns the process exit status (see common/errors.h).
#pragma once
#include <string>
#include <vector>

namespace bedlab::cli {

using ArgList = std::vector<std::string>;
int cmd_run(const ArgList& args);
int cmd_resume(const ArgList& args);
int cmd_scene(const ArgList& args);
int cmd_bench(const ArgList& args);
int cmd_render(const ArgList& args);
int cmd_movie(const ArgList& args);  // movie RUN_DIR (app/cli/cmd_movie.cpp)
int cmd_study(const ArgList& args);  // study accuracy (app/cli/cmd_study.cpp)
int cmd_export(const ArgList& args);  // export RUN --out FILE.h5 (app/cli/cmd_export.cpp)

}  // namespace bedlab::cli
