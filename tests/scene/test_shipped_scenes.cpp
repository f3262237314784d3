// Every scene shipped in resources/scenes/ parses and validates.
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/scene.h"

TEST(ShippedScenes, AllParse) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BEDLAB_SOURCE_DIR) / "resources" / "scenes")) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(bedlab::load_scene_file(e.path().string()));
    ++n;
  }
  EXPECT_GE(n, 2);
}
