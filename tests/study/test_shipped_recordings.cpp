// Every recording a shipped scene names (gui.recording) is there, opens with the ordinary
// reader, is a compact recording, holds the scene's particles and gas model at more than one
// time, and stays small enough to ship (a few MB).
#include <gtest/gtest.h>

#include <filesystem>

#include "io/hdf5_snapshots.h"
#include "scene/scene.h"

using namespace bedlab;
namespace fs = std::filesystem;

TEST(ShippedRecordings, EveryNamedRecordingOpensAndIsCompact) {
  int named = 0;
  for (const auto& e : fs::directory_iterator(BEDLAB_SCENES_DIR)) {
    if (e.path().extension() != ".json") continue;
    const Scene s = load_scene_file(e.path().string());
    for (const std::string& file : s.gui.recording) {
      SCOPED_TRACE(e.path().filename().string() + " -> " + file);
      ++named;
      ASSERT_TRUE(fs::exists(file));
      EXPECT_LT(fs::file_size(file), 6u << 20) << "a shipped recording should stay under 6 MB";
      SnapshotReader r(file);
      ASSERT_GE(r.count(), 2u);
      EXPECT_FALSE(r.salvaged());
      const Frame f = r.frame(r.count() - 1);
      EXPECT_GT(f.count(), 0u);
      EXPECT_TRUE(f.method == "cfd-dem" || f.method == "lbm-dem") << f.method;
      EXPECT_EQ(r.index().back().real_bytes, 4) << "not a compact recording (bedlab-cli export)";
      EXPECT_TRUE(r.run_metadata().contains("recording"));
    }
    EXPECT_FALSE(s.gui.recording_note.empty() && !s.gui.recording.empty()) << "a recording needs its one-line note";
  }
  EXPECT_GE(named, 2) << "teach-convection names the recorded Table 1 pair";
}
