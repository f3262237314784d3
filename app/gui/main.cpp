// bedlab: the GUI. Live runs of resources/scenes/*.json with the solver in its own thread,
// replay of saved HDF5 runs, scripted captures (--screenshot/--quit-after), --measure-fps and
// --self-test. See docs/rendering-on-debian.md.
#include <QApplication>
#include <QSurfaceFormat>

#include <cstdio>

#include "common/errors.h"
#include "gui_options.h"
#include "qt/gl_surface_format.h"
#include "qt/main_window.h"
#include "scene/scene.h"
#include "scripted_runs.h"

int main(int argc, char** argv) {
  // Before QApplication (ui/qt/gl_surface_format.h).
  bedlab::gui::set_vtk_default_surface_format();
  QApplication app(argc, argv);
  QApplication::setApplicationName("bedlab");

  using namespace bedlab;
  gui::GuiOptions o;
  try {
    o = gui::parse_gui_options(QApplication::arguments());
  } catch (const InputError& e) {
    std::fprintf(stderr, "bedlab: %s\n", e.what());
    return kExitBadInput;
  }
  gui::MainWindow w;
  w.resize(o.width, o.height);
  w.set_scene_list(gui::scene_files(), o.scene);
  try {
    if (!o.replay.isEmpty()) {
      w.open_replay(o.replay);
    } else {
      (void)load_scene_file(o.scene.toStdString(), o.overrides);  // bad scene: exit 2, not a dialog
      w.load_scene(o.scene, o.overrides);
      if (o.u) w.set_inlet_velocity(*o.u);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "bedlab: %s\n", e.what());
    return kExitBadInput;
  }
  w.show();
  if (o.play) w.set_playing(true);

  if (o.self_test) gui::schedule_self_test(w, o.screenshot);
  else if (o.measure_s > 0) gui::schedule_measurement(w, o.measure_s, o.measure_paused);
  else if (!o.screenshot.isEmpty()) gui::schedule_screenshot_and_quit(w, o.screenshot, o.quit_after_s >= 0 ? o.quit_after_s : 2.0);
  else if (o.quit_after_s >= 0) gui::schedule_screenshot_and_quit(w, QString(), o.quit_after_s);
  return QApplication::exec();
}
