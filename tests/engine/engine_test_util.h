#pragma once
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace bedlab::test {

// A small settling scene: `n` particles of 1 mm in a 6 x 12 x 3 mm box.
inline Json small_scene(int n = 60, double duration = 0.01) {
  return Json{{"version", 1},
              {"name", "small"},
              {"domain", {{"size_m", {0.006, 0.012, 0.003}}}},
              {"particles",
               {{"count", n},
                {"diameter_m", 0.001},
                {"density_kg_per_m3", 1000},
                {"material", {{"kn_N_per_m", 1000}, {"kt_N_per_m", 500}, {"restitution", 0.9}, {"friction", 0.1}}}}},
              {"packing", {{"kind", "random_fill"}, {"seed", 3}}},
              {"run", {{"duration_s", duration}}}};
}

inline std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("bedlab_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace bedlab::test
