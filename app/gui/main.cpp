// bedlab: the GUI. Live runs of resources/scenes/*.json with the solver in its own thread,
// replay of saved HDF5 runs, two runs side by side (--compare), two scenes live side by side
// (--compare-live), movie export, scripted captures (--screenshot/--quit-after), --measure-fps and
// --self-test. See docs/rendering-on-debian.md.
#include <QApplication>
#include <QCoreApplication>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstring>

#include "common/errors.h"
#include "gui_options.h"
#include "qt/gl_surface_format.h"
#include "qt/main_window.h"
#include "scene/scene.h"
#include "scripted_runs.h"

namespace {
// --help and --version print and exit before any window exists, so they work without a
// display (a QApplication would abort on a missing Qt platform plugin).
bool asks_for_text_only(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* f : {"--help", "-h", "--help-all", "--version", "-v"})
      if (!std::strcmp(argv[i], f)) return true;
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace bedlab;
  if (asks_for_text_only(argc, argv)) {
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationName("bedlab");
    QCoreApplication::setApplicationVersion(BEDLAB_VERSION);
    try {
      (void)gui::parse_gui_options(QCoreApplication::arguments());  // prints and exits
    } catch (const InputError& e) {
      std::fprintf(stderr, "bedlab: %s\n", e.what());
      return kExitBadInput;
    }
    return kExitOk;
  }
  // Before QApplication (ui/qt/gl_surface_format.h).
  gui::set_vtk_default_surface_format();
  QApplication app(argc, argv);
  QApplication::setApplicationName("bedlab");
  QApplication::setApplicationVersion(BEDLAB_VERSION);

  gui::GuiOptions o;
  try {
    o = gui::parse_gui_options(QApplication::arguments());
  } catch (const InputError& e) {
    std::fprintf(stderr, "bedlab: %s\n", e.what());
    return kExitBadInput;
  }
  gui::MainWindow w;
  w.resize(o.width, o.height);
  w.set_scene_list(gui::scene_files(), o.compare_live.isEmpty() ? o.scene : QString());
  try {
    if (!o.compare.isEmpty()) {
      w.open_compare(o.compare[0], o.compare[1]);
    } else if (!o.compare_live.isEmpty()) {
      w.open_compare_live(o.compare_live[0], o.compare_live[1], o.overrides);
      if (o.u) w.set_inlet_velocity(*o.u);
    } else if (!o.replay.isEmpty()) {
      w.open_replay(o.replay);
    } else {
      (void)load_scene_file(o.scene.toStdString(), o.overrides);  // bad scene: exit 2, not a dialog
      w.load_scene(o.scene, o.overrides);
      if (o.u) w.set_inlet_velocity(*o.u);
      if (o.default_scene && !o.play)
        w.set_hint("Paused: press Play (or Space) to start.");
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "bedlab: %s\n", e.what());
    return kExitBadInput;
  }
  w.show();
  if (o.play) w.set_playing(true);

  if (!o.export_movie.isEmpty()) gui::schedule_movie_export_and_quit(w, o.export_movie);
  else if (o.self_test) gui::schedule_self_test(w, o.screenshot);
  else if (o.measure_s > 0) gui::schedule_measurement(w, o.measure_s, o.measure_paused);
  else if (!o.screenshot.isEmpty()) gui::schedule_screenshot_and_quit(w, o.screenshot, o.quit_after_s >= 0 ? o.quit_after_s : 2.0);
  else if (o.quit_after_s >= 0) gui::schedule_screenshot_and_quit(w, QString(), o.quit_after_s);
  return QApplication::exec();
}
