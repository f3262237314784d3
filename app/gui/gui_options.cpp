#include "gui_options.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include "common/errors.h"

namespace bedlab::gui {
namespace {
double number(const QString& s, const char* flag, double lo, double hi) {
  bool ok = false;
  const double v = s.toDouble(&ok);
  if (!ok || !(v >= lo && v <= hi))
    throw InputError(flag, "'" + s.toStdString() + "' is not a number in [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
  return v;
}
// A scene file path, or a name in resources/scenes (with or without .json); throws naming `flag`.
QString resolve_scene(const QString& given, const char* flag) {
  QString scene = given;
  if (!QFileInfo::exists(scene))
    scene = QDir::cleanPath(QString(BEDLAB_SCENES_DIR) + "/" + scene + (scene.endsWith(".json") ? "" : ".json"));
  if (!QFileInfo::exists(scene))
    throw InputError(flag, "no scene file \"" + given.toStdString() + "\" (nor " + scene.toStdString() + ")");
  return QFileInfo(scene).absoluteFilePath();
}
}  // namespace

QStringList scene_files() {
  QDir d(BEDLAB_SCENES_DIR);
  QStringList out;
  for (const QFileInfo& f : d.entryInfoList({"*.json"}, QDir::Files, QDir::Name)) out << f.absoluteFilePath();
  return out;
}

GuiOptions parse_gui_options(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("bedlab: fluidised-bed simulator GUI");
  p.addHelpOption();
  p.addVersionOption();
  p.addOption({"scene", "Scene file or name in resources/scenes (default demo-bubbling, opened paused).", "S"});
  p.addOption({"set", "Scene override a.b.c=value (repeatable).", "A=V"});
  p.addOption({"particles", "Override particles.count.", "N"});
  p.addOption({"open", "Replay a saved run (run directory or its snapshots.h5).", "RUN"});
  p.addOption({"play", "Start running at once."});
  p.addOption({"u", "Initial inlet velocity (m/s), as if the slider were moved.", "U"});
  p.addOption({"screenshot", "Save the window as PNG (at --quit-after, else after 2 s) and quit.", "FILE"});
  p.addOption({"quit-after", "Quit after this many wall seconds.", "SECONDS"});
  p.addOption({"measure-fps", "Play for SECONDS, print view fps, slider-to-frame latency and the wall time from Play to the first void "
                         "(core/metrics/first_void.h), quit.", "SECONDS"});
  p.addOption({"measure-paused", "With --measure-fps: keep the solver paused (drawing cost alone)."});
  p.addOption({"self-test", "Play, move the U slider, check the solver's U and the picture, quit (exit 0 = pass)."});
  p.addOption({"size", "Window size WxH (default 1280x800; 1600x1000 with --compare).", "WxH"});
  p.addOption({"compare", "Show two saved runs side by side, one clock: bedlab --compare RUN_A RUN_B "
                          "(run directories or their snapshots.h5)."});
  p.addOption({"compare-live", "Run two scenes live side by side, one U slider and one clock: bedlab --compare-live "
                               "SCENE_A SCENE_B (files or names in resources/scenes; --set/--particles apply to both)."});
  p.addOption({"export-movie", "With --open or --compare: render every snapshot into FILE.mp4 (ffmpeg) and quit.", "FILE"});
  p.addPositionalArgument("runs", "With --compare: the two runs RUN_A RUN_B; with --compare-live: the two scenes.",
                          "[RUN_A RUN_B | SCENE_A SCENE_B]");
  p.process(args);

  GuiOptions o;
  o.scene = resolve_scene(p.isSet("scene") ? p.value("scene") : kDefaultScene, "--scene");
  for (const QString& s : p.values("set")) o.overrides.push_back(s.toStdString());
  if (p.isSet("particles"))
    o.overrides.push_back("particles.count=" + std::to_string(long(number(p.value("particles"), "--particles", 1, 1e7))));
  o.replay = p.value("open");
  if (p.isSet("compare") && p.isSet("compare-live"))
    throw InputError("--compare-live", "cannot be combined with --compare");
  if (p.isSet("compare-live")) {
    const QStringList given = p.positionalArguments();
    if (given.size() != 2)
      throw InputError("--compare-live", "expects two scenes SCENE_A SCENE_B (files or names in resources/scenes), got " +
                                             std::to_string(given.size()));
    if (!o.replay.isEmpty()) throw InputError("--compare-live", "cannot be combined with --open");
    o.compare_live = {resolve_scene(given[0], "--compare-live SCENE_A"), resolve_scene(given[1], "--compare-live SCENE_B")};
    o.width = 1600;
    o.height = 1000;
  } else if (p.isSet("compare")) {
    o.compare = p.positionalArguments();
    if (o.compare.size() != 2)
      throw InputError("--compare", "expects two runs RUN_A RUN_B (run directories or snapshots.h5), got " +
                                        std::to_string(o.compare.size()));
    if (!o.replay.isEmpty()) throw InputError("--compare", "cannot be combined with --open");
    o.width = 1600;
    o.height = 1000;
  } else if (!p.positionalArguments().isEmpty()) {
    throw InputError(p.positionalArguments().front().toStdString(),
                     "unexpected argument (runs are given with --compare, scenes with --compare-live)");
  }
  o.export_movie = p.value("export-movie");
  if (!o.export_movie.isEmpty() && o.replay.isEmpty() && o.compare.isEmpty())
    throw InputError("--export-movie", "needs a saved run: --open RUN or --compare RUN_A RUN_B");
  o.default_scene = !p.isSet("scene") && o.replay.isEmpty() && o.compare.isEmpty() && o.compare_live.isEmpty();
  o.play = p.isSet("play");
  if (p.isSet("u")) o.u = number(p.value("u"), "--u", 0, 20);
  o.screenshot = p.value("screenshot");
  if (p.isSet("quit-after")) o.quit_after_s = number(p.value("quit-after"), "--quit-after", 0, 1e6);
  if (p.isSet("measure-fps")) o.measure_s = number(p.value("measure-fps"), "--measure-fps", 1, 3600);
  o.self_test = p.isSet("self-test");
  o.measure_paused = p.isSet("measure-paused");
  if (p.isSet("size")) {
    const QStringList wh = p.value("size").split('x');
    if (wh.size() != 2) throw InputError("--size", "expected WxH, e.g. 1280x800");
    o.width = int(number(wh[0], "--size", 320, 8192));
    o.height = int(number(wh[1], "--size", 240, 8192));
  }
  return o;
}

}  // namespace bedlab::gui
