// Command line of the bedlab GUI.
#pragma once
#include <QString>
#include <QStringList>
#include <optional>
#include <string>
#include <vector>

namespace bedlab::gui {

// The scene a GUI started without --scene or --open shows (paused, with a hint to press Play).
inline constexpr const char* kDefaultScene = "demo-bubbling";

struct GuiOptions {
  QString scene;                    // path to a scene JSON (resolved from a name too)
  std::vector<std::string> overrides;  // --set a.b=c, --particles N
  bool default_scene = false;       // neither --scene nor --open was given
  QString replay;                   // --open FILE.h5
  QStringList compare;              // --compare RUN_A RUN_B (HDF5 files or run directories)
  QStringList compare_live;         // --compare-live SCENE_A SCENE_B (scene files, resolved like --scene)
  bool play = false;
  std::optional<double> u;
  QString screenshot;
  QString export_movie;             // --export-movie FILE.mp4 (replay / compare), then quit
  double quit_after_s = -1;
  double measure_s = -1;            // --measure-fps SECONDS
  bool self_test = false;
  bool measure_paused = false;      // --measure-paused: the same with the solver paused
  int width = 1280, height = 800;
};

// The scene files offered in the picker (resources/scenes/*.json), sorted.
QStringList scene_files();
// Parses argv (after QApplication); throws InputError naming the flag.
GuiOptions parse_gui_options(const QStringList& args);

}  // namespace bedlab::gui
