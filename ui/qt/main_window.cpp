#include "qt/main_window.h"

#include <cstdio>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QKeySequence>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>
#include <optional>
#include <thread>

#include <vtkGenericOpenGLRenderWindow.h>

#include "common/errors.h"
#include "qt/control_panel.h"
#include "qt/live_compare.h"
#include "qt/replay_source.h"
#include "qt/vtk_view_widget.h"
#include "runner/simulation_stepper.h"
#include "views/movie_encoder.h"
#include "views/run_files.h"
#include "views/run_track.h"
#include "scene/quality_presets.h"
#include "scene/scene.h"

namespace bedlab::gui {

struct MainWindow::Compare {
  Compare(const QString& a, const QString& b) : run{views::RunTrack(a.toStdString(), "RUN_A"), views::RunTrack(b.toStdString(), "RUN_B")} {
    times = views::merged_times(run[0], run[1]);
  }
  std::array<views::RunTrack, 2> run;
  std::vector<double> times;
  double t = 0;
  views::ColourBy ranged_colour{};
  views::SliceField ranged_field{};
  std::optional<views::ColourRange> particle_range, slice_range;
};

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  auto* split = new QSplitter(Qt::Vertical, this);
  view_ = new VtkViewWidget(split, true);
  view_->setObjectName("bedView");
  chart_view_ = new VtkViewWidget(split, false);
  chart_view_->setObjectName("chartView");
  split->addWidget(view_);
  split->addWidget(chart_view_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  panel_ = new ControlPanel(this);
  auto* outer = new QSplitter(Qt::Horizontal, this);
  outer->addWidget(split);
  outer->addWidget(panel_);
  outer->setStretchFactor(0, 1);
  setCentralWidget(outer);
  status_ = new QLabel(this);
  status_->setObjectName("status");
  statusBar()->addWidget(status_, 1);

  // Front view: the beds are thin slabs, and voids spanning the thickness show best face on.
  opts_.camera = views::CameraPreset::Front;
  scene_.attach(view_->render_window(), views::Layout::SideBySide);
  chart_view_->render_window()->AddRenderer(chart_.renderer());
  dp_series_.name = "pressure drop";
  chart_.set({}, {"Pressure drop", "t (s)", "dP (Pa)"});

  view_->set_before_render([this] {
    if (camera_pending_) {
      scene_.apply_camera(camera_request_);
      camera_pending_ = false;
    }
    if ((compare_ || live_compare_) && scene_dirty_) {
      if (!compare_attached_) {
        scene_.detach();
        compare_view_.attach(view_->render_window(), compare_layout_);
        compare_attached_ = true;
      }
      views::ViewOptions o = opts_;
      o.layout = compare_layout_;
      if (compare_) {
        auto& c = *compare_;
        o.particle_range = c.particle_range;
        o.slice_range = c.slice_range;
        const Frame fa = c.run[0].frame_at(c.t);  // a copy: each track caches one frame
        compare_view_.update(c.t, fa, c.run[1].frame_at(c.t), {c.run[0].side_at(c.t), c.run[1].side_at(c.t)}, o);
      } else {
        const LiveCompare& l = *live_compare_;
        const Frame &fa = *l.shown(0).frame, &fb = *l.shown(1).frame;
        views::RangeAccumulator acc;  // one colour map over the two beds on screen
        acc.add(fa, o);
        acc.add(fb, o);
        acc.apply_to(o);
        compare_view_.update(l.clock_s(), fa, fb, l.sides(), o, l.clock_text());
      }
      scene_dirty_ = false;
    } else if (scene_dirty_ && shown_) {
      scene_.update(*shown_, opts_);
      scene_dirty_ = false;
    }
  });
  connect(view_, &VtkViewWidget::rendered, this, [this] {
    metrics_.render_took(view_->last_render_ms());
    metrics_.frame_drawn(shown_snap_ ? shown_snap_->stats.commands_applied : 0);
    emit frame_drawn();
    if (continuous_) {
      scene_dirty_ = true;
      view_->update();
    }
  });

  poll_timer_ = new QTimer(this);
  poll_timer_->setTimerType(Qt::PreciseTimer);
  connect(poll_timer_, &QTimer::timeout, this, &MainWindow::poll_runner);
  poll_timer_->start(5);
  chart_timer_ = new QTimer(this);
  connect(chart_timer_, &QTimer::timeout, this, &MainWindow::refresh_chart);
  chart_timer_->start(250);
  status_timer_ = new QTimer(this);
  connect(status_timer_, &QTimer::timeout, this, &MainWindow::refresh_status);
  status_timer_->start(500);
  replay_timer_ = new QTimer(this);
  connect(replay_timer_, &QTimer::timeout, this, [this] {
    const int count = compare_ ? int(compare_->times.size()) : replay_ ? int(replay_->count()) : 0;
    const int next = panel_->scrubber()->value() + 1;
    if (next >= count) set_playing(false);
    else panel_->set_scrub_index(next);
  });

  connect(panel_, &ControlPanel::scene_chosen, this, [this](const QString& p) { load_scene(p); });
  connect(panel_, &ControlPanel::open_file_requested, this, &MainWindow::choose_replay_file);
  connect(panel_, &ControlPanel::play_toggled, this, &MainWindow::set_playing);
  connect(panel_, &ControlPanel::step_clicked, this, [this] {
    if (runner_) runner_->step(1);
    else if (live_compare_) live_compare_->step();
  });
  connect(panel_, &ControlPanel::reset_clicked, this, &MainWindow::reset_live);
  connect(panel_, &ControlPanel::u_changed, this, [this](double u) {
    if (runner_) metrics_.u_posted(runner_->set_inlet_velocity(u));
    else if (live_compare_) live_compare_->set_inlet_velocity(u);
  });
  connect(panel_, &ControlPanel::view_options_changed, this, &MainWindow::view_options_changed);
  connect(panel_, &ControlPanel::camera_clicked, this, [this](views::CameraPreset p) {
    opts_.camera = p;
    camera_request_ = p;
    camera_pending_ = true;
    view_->update();
  });
  connect(panel_, &ControlPanel::preset_chosen, this, [this](const QString& name) { apply_quality_preset(name); });
  connect(panel_, &ControlPanel::export_clicked, this, &MainWindow::export_png);
  connect(panel_, &ControlPanel::scrub_changed, this, &MainWindow::show_index);
  connect(panel_, &ControlPanel::movie_clicked, this, &MainWindow::export_movie_dialog);

  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), this);
  connect(space, &QShortcut::activated, this, [this] { set_playing(!panel_->play_button()->isChecked()); });
  auto* reset = new QShortcut(QKeySequence(Qt::Key_R), this);
  connect(reset, &QShortcut::activated, this, &MainWindow::reset_live);
  resize(1280, 800);
}

MainWindow::~MainWindow() { stop_live(); }

void MainWindow::reset_live() {
  if (runner_) {
    runner_->reset();
    runner_->set_inlet_velocity(panel_->u());  // the slider keeps its U across a reset
  } else if (live_compare_) {
    live_compare_->reset(panel_->u());
  }
}

void MainWindow::stop_live() {
  if (compare_attached_) {  // back to the single-bed scene
    compare_view_.detach();
    compare_attached_ = false;
    scene_.attach(view_->render_window(), views::Layout::SideBySide);
    chart_view_->show();
  }
  compare_.reset();
  live_compare_.reset();  // joins both solver threads
  runner_.reset();  // joins the solver thread
  shown_snap_.reset();
  pending_snap_.reset();
}

void MainWindow::set_scene_list(const QStringList& paths, const QString& current) {
  panel_->set_scenes(paths, current);
}

void MainWindow::start_live(runner::StepperFactory factory, const QString& title, double u_max) {
  stop_live();
  replay_.reset();
  replay_timer_->stop();
  recording_note_.clear();
  runner::RunnerOptions o;
  o.publish_interval_s = 1.0 / 120;
  // Leave a core for drawing (llvmpipe renders on the CPU): the solver gets the others.
  o.solver_threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
  o.nice_increment = 10;
  runner_ = std::make_unique<runner::SolverRunner>(std::move(factory), o);
  title_ = title;
  setWindowTitle("bedlab — " + title);
  panel_->set_replay(false, 0);
  panel_->set_live_beds(1);
  panel_->set_u_range(u_max);
  panel_->set_u(runner_->latest()->stats.inlet_velocity_m_per_s);
  panel_->set_playing(false);
  dp_series_.x.clear();
  dp_series_.y.clear();
  history_cursor_ = 0;
  history_generation_ = 0;
  seen_serial_ = 0;
  scene_.set_extra_text("");
  live_scene_.reset();
  preset_.clear();
  panel_->set_presets_enabled(false);
  poll_runner();
}

std::uint64_t MainWindow::apply_quality_preset(const QString& name) {
  const auto* p = find_preset(name.toStdString());
  if (!runner_ || !live_scene_ || !p) return 0;
  Scene s = *live_scene_;
  if (!apply_preset(s, *p)) return 0;
  const bool lbm = s.gas.model == GasModel::Lbm;
  const std::uint64_t seq = runner_->set_parameter(lbm ? "gas.lbm" : "gas.cfd", (lbm ? s.gas.lbm : s.gas.cfd).dump());
  preset_ = name;
  return seq;
}

void MainWindow::load_scene(const QString& path, const std::vector<std::string>& overrides) {
  try {
    Scene s = load_scene_file(path.toStdString(), overrides);
    if (open_recording(s)) return;
    // Slider range: twice the largest scheduled U, at least 1 m/s, at most the live-U bound.
    const double u_max = std::max(1.0, 2.0 * s.gas.inlet.max_velocity_m_per_s());
    const QString name = QString::fromStdString(s.name.empty() ? QFileInfo(path).baseName().toStdString() : s.name);
    auto keep = std::make_unique<Scene>(s);
    start_live(runner::simulation_factory(std::move(s)), name, std::min(u_max, kMaxInletVelocity_m_per_s));
    const bool gas = keep->gas.model != GasModel::None;
    live_scene_ = std::move(keep);
    panel_->set_presets_enabled(gas);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bedlab: cannot load %s: %s\n", path.toUtf8().constData(), e.what());
    QMessageBox::warning(this, "bedlab", QString("Cannot load %1:\n%2").arg(path, e.what()));
  }
}

bool MainWindow::open_recording(const Scene& s) {
  const auto& rec = s.gui.recording;
  if (rec.empty()) return false;
  for (const std::string& f : rec)
    if (!QFileInfo::exists(QString::fromStdString(f))) {
      set_hint(QString("Recording %1 is missing: running the scene live.").arg(QString::fromStdString(f)));
      return false;
    }
  if (rec.size() == 1) open_replay(QString::fromStdString(rec[0]));
  else open_compare(QString::fromStdString(rec[0]), QString::fromStdString(rec[1]));
  recording_note_ = QString::fromStdString(s.gui.recording_note);
  if (rec.size() == 1) set_hint(recording_note_);
  live_scene_.reset();
  panel_->set_presets_enabled(false);
  return true;
}

const views::CompareScene* MainWindow::compare_scene() const { return comparing() ? &compare_view_ : nullptr; }

void MainWindow::open_compare_live(const QString& scene_a, const QString& scene_b,
                                   const std::vector<std::string>& overrides) {
  std::array<std::string, 2> name;
  std::vector<Scene> scenes;
  const QString path[2] = {scene_a, scene_b};
  for (int i = 0; i < 2; ++i) {
    const std::string p = path[i].toStdString(), field = i == 0 ? "SCENE_A" : "SCENE_B";
    try {
      scenes.push_back(load_scene_file(p, overrides));
    } catch (const std::exception& e) {
      const std::string why = e.what();
      throw InputError(field, why.find(p) != std::string::npos ? why : "\"" + p + "\": " + why);
    }
    const Scene& s = scenes.back();
    name[std::size_t(i)] = s.name.empty() ? QFileInfo(path[i]).completeBaseName().toStdString() : s.name;
  }
  auto live = std::make_unique<LiveCompare>(std::move(scenes[0]), std::move(scenes[1]), name);  // throws
  stop_live();
  replay_.reset();
  replay_timer_->stop();
  live_compare_ = std::move(live);
  const bool slices = live_compare_->shown(0).frame->slice && live_compare_->shown(1).frame->slice;
  compare_layout_ = slices ? views::Layout::SideBySide : views::Layout::Particles;
  opts_.camera = views::CameraPreset::Front;
  camera_request_ = opts_.camera;
  title_ = QString::fromStdString(name[0] + " | " + name[1]);
  setWindowTitle("bedlab — compare live " + title_);
  chart_view_->hide();  // the comparison draws its own charts under each bed
  panel_->set_replay(false, 0);
  panel_->set_live_beds(2);
  panel_->set_u_range(live_compare_->u_max_m_per_s());
  panel_->set_u(live_compare_->shown(0).stats.inlet_velocity_m_per_s);
  panel_->set_playing(false);
  live_scene_.reset();
  preset_.clear();
  panel_->set_presets_enabled(false);
  shown_ = nullptr;
  scene_dirty_ = true;
  view_->update();
}

void MainWindow::open_compare(const QString& run_a, const QString& run_b) {
  auto c = std::make_unique<Compare>(run_a, run_b);  // throws InputError naming the run
  stop_live();
  recording_note_.clear();
  replay_.reset();
  compare_ = std::move(c);
  const Frame& a = compare_->run[0].frame(0);
  const bool slices = bool(a.slice) && bool(compare_->run[1].frame(0).slice);
  compare_layout_ = slices ? views::Layout::SideBySide : views::Layout::Particles;
  opts_.camera = views::CameraPreset::Front;
  camera_request_ = opts_.camera;
  title_ = QString::fromStdString(compare_->run[0].scene_name() + " | " + compare_->run[1].scene_name());
  setWindowTitle("bedlab — compare " + title_);
  chart_view_->hide();  // the comparison draws its own charts under each bed
  panel_->set_replay(true, int(compare_->times.size()));
  panel_->set_playing(false);
  refresh_compare_ranges();
  show_index(0);
}

void MainWindow::refresh_compare_ranges() {
  if (!compare_) return;
  auto& c = *compare_;
  views::ViewOptions o = opts_;
  o.particle_range.reset();
  o.slice_range.reset();
  views::RangeAccumulator acc;  // one colour range over both runs, as bedlab-cli render --compare
  for (auto& r : c.run)
    for (std::size_t i = 0; i < r.count(); ++i) acc.add(r.frame(i), o);
  acc.apply_to(o);
  c.particle_range = o.particle_range;
  c.slice_range = o.slice_range;
  c.ranged_colour = o.colour_by;
  c.ranged_field = o.slice_field;
}

void MainWindow::show_index(int i) {
  if (compare_) {
    if (i < 0 || std::size_t(i) >= compare_->times.size()) return;
    compare_->t = compare_->times[std::size_t(i)];
    shown_ = nullptr;
    scene_dirty_ = true;
    view_->update();
    return;
  }
  if (replay_ && i >= 0 && std::size_t(i) < replay_->count()) show_frame(replay_->frame(std::size_t(i)));
}

std::size_t MainWindow::export_movie(const QString& path, double fps) {
  const int count = compare_ ? int(compare_->times.size()) : replay_ ? int(replay_->count()) : 0;
  if (count == 0) throw InputError("movie", "open a saved run (replay) or a comparison first");
  set_playing(false);
  const int keep = panel_->scrubber()->value();
  const QImage first = view_->grabFramebuffer();
  views::MovieEncoder movie(path.toStdString(), first.width(), first.height(), fps);
  for (int i = 0; i < count; ++i) {
    panel_->set_scrub_index(i);
    show_index(i);  // set_scrub_index emits only on a change
    const QImage img = view_->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
    std::vector<unsigned char> rgb(std::size_t(img.width()) * img.height() * 3);
    for (int y = 0; y < img.height(); ++y)
      std::copy_n(img.constScanLine(y), std::size_t(img.width()) * 3, rgb.data() + std::size_t(y) * img.width() * 3);
    movie.add_frame(rgb);
    status_->setText(QString("movie: frame %1 / %2").arg(i + 1).arg(count));
  }
  movie.finish();
  panel_->set_scrub_index(keep);
  show_index(keep);
  return movie.frames();
}

void MainWindow::export_movie_dialog() {
  const QString f = QFileDialog::getSaveFileName(this, "Export movie", QDir::currentPath() + "/bedlab.mp4", "MP4 (*.mp4)");
  if (f.isEmpty()) return;
  try {
    const std::size_t n = export_movie(f);
    status_->setText(QString("movie: %1 frames written to %2").arg(n).arg(f));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, "bedlab", e.what());
  }
}

void MainWindow::open_replay(const QString& h5_path) {
  auto src = std::make_unique<ReplaySource>(
      run_snapshots_file(h5_path.toStdString(), "--open"));  // throws InputError
  stop_live();
  recording_note_.clear();
  replay_ = std::move(src);
  title_ = QFileInfo(h5_path).fileName();
  setWindowTitle("bedlab — replay " + title_);
  panel_->set_replay(true, int(replay_->count()));
  panel_->set_playing(false);
  scene_.set_extra_text("replay: " + title_.toStdString());
  chart_.set({replay_->pressure_series()}, {"Pressure drop", "t (s)", "dP (Pa)"});
  chart_view_->update();
  if (replay_->count() > 0) show_frame(replay_->frame(0));
}

void MainWindow::choose_replay_file() {
  const QString f = QFileDialog::getOpenFileName(this, "Open a saved run", QDir::currentPath(), "HDF5 (*.h5)");
  if (f.isEmpty()) return;
  try {
    open_replay(f);
  } catch (const std::exception& e) {
    QMessageBox::warning(this, "bedlab", e.what());
  }
}

void MainWindow::set_hint(const QString& line) {
  hint_ = line;
  scene_.set_extra_text(line.toStdString());
  scene_dirty_ = true;
  view_->update();
}

void MainWindow::set_playing(bool play) {
  if (play && !hint_.isEmpty()) set_hint(QString());
  panel_->set_playing(play);
  if (runner_) {
    if (play) runner_->resume();
    else runner_->pause();
  } else if (live_compare_) {
    live_compare_->play(play);
  } else if (replay_ || compare_) {
    if (play) replay_timer_->start(100);
    else replay_timer_->stop();
  }
}

void MainWindow::set_inlet_velocity(double u) {
  panel_->set_u(u);
  if (runner_) metrics_.u_posted(runner_->set_inlet_velocity(u));
  else if (live_compare_) live_compare_->set_inlet_velocity(u);
}

void MainWindow::show_frame(std::shared_ptr<const Frame> f) {
  shown_ = std::move(f);
  scene_dirty_ = true;
  const bool field = shown_ && shown_->field;
  if (field != slice_movable_) {
    slice_movable_ = field;
    panel_->set_slice_position_enabled(field, field ? "Plane position along the slice normal"
                                                    : "This run publishes only the solver's mid-plane slice");
  }
  view_->update();
}

void MainWindow::poll_runner() {
  if (live_compare_ && live_compare_->poll()) {
    scene_dirty_ = true;
    view_->update();
  }
  if (!runner_) return;
  const std::uint64_t s = runner_->serial();
  if (s == seen_serial_) return;
  seen_serial_ = s;
  shown_snap_ = runner_->latest();
  show_frame(shown_snap_->frame);
}

void MainWindow::view_options_changed() {
  double extent = 0;
  const Frame* f = compare_         ? &compare_->run[0].frame_at(compare_->t)
                   : live_compare_ ? live_compare_->shown(0).frame.get()
                                   : shown_.get();
  if (f) {
    const int axis = f->slice ? f->slice->normal_axis : 2;
    extent = f->box[axis];
  }
  panel_->apply_to(opts_, extent);
  if (compare_ && (compare_->ranged_colour != opts_.colour_by || compare_->ranged_field != opts_.slice_field))
    refresh_compare_ranges();
  scene_dirty_ = true;
  view_->update();
}

void MainWindow::refresh_chart() {
  if (!runner_) return;
  auto samples = runner_->history().read_since(&history_cursor_);
  if (samples.empty()) return;
  for (const auto& s : samples) {
    if (s.generation != history_generation_) {
      history_generation_ = s.generation;
      dp_series_.x.clear();
      dp_series_.y.clear();
    }
    // Pressure drop when the run has gas; otherwise the bed height (a settling run).
    auto it = s.values.find("pressure_drop_Pa");
    const bool dp = it != s.values.end();
    if (!dp) it = s.values.find("bed_height_m");
    if (it == s.values.end()) continue;
    if (dp != chart_is_dp_ || dp_series_.x.empty()) {
      if (dp != chart_is_dp_) { dp_series_.x.clear(); dp_series_.y.clear(); }
      chart_is_dp_ = dp;
    }
    dp_series_.x.push_back(s.time_s);
    dp_series_.y.push_back(dp ? it->second : 1e3 * it->second);
  }
  views::thin_series(dp_series_);  // keep the chart cheap
  if (chart_is_dp_) chart_.set({dp_series_}, {"Pressure drop", "t (s)", "dP (Pa)"});
  else chart_.set({dp_series_}, {"Bed height", "t (s)", "bed height (mm)"});
  chart_view_->update();
}

void MainWindow::refresh_status() {
  QString text;
  if (runner_ && shown_snap_) {
    const auto& st = shown_snap_->stats;
    text = QString("step %1 ms | steps %2 | t = %3 s | sim speed %4 sim s / wall s | view %5 fps (draw %6 ms) | N = %7")
               .arg(st.step_cost_ms, 0, 'f', 2)
               .arg(st.steps)
               .arg(st.time_s, 0, 'f', 4)
               .arg(st.sim_speed, 0, 'g', 3)
               .arg(metrics_.fps(), 0, 'f', 1)
               .arg(metrics_.mean_render_ms(), 0, 'f', 1)
               .arg(shown_ ? qulonglong(shown_->count()) : 0);
    if (!st.error.empty()) text += " | " + QString::fromStdString(st.error);
    panel_->set_readout(QString("%1\nsim speed: %2 sim s per wall s\nsolver: %3 ms/step (dt = %4 s)%5")
                            .arg(title_)
                            .arg(st.sim_speed, 0, 'g', 3)
                            .arg(st.step_cost_ms, 0, 'f', 2)
                            .arg(st.dt_s, 0, 'g', 3)
                            .arg(live_scene_ && live_scene_->gas.model != GasModel::None
                                     ? "\ngas quality: " + (preset_.isEmpty() ? QString("scene's own") : preset_)
                                     : QString()));
  } else if (live_compare_) {
    auto& l = *live_compare_;
    QString beds;
    for (int i = 0; i < 2; ++i) {
      const auto st = l.runner(i).latest()->stats;
      beds += QString("%1: t = %2 s, step %3 ms, sim speed %4 sim s / wall s%5 | ")
                  .arg(LiveCompare::kSideName[i])
                  .arg(st.time_s, 0, 'f', 4)
                  .arg(st.step_cost_ms, 0, 'f', 2)
                  .arg(st.sim_speed, 0, 'g', 3)
                  .arg(st.error.empty() ? QString() : " (" + QString::fromStdString(st.error) + ")");
    }
    text = beds + QString("view %1 fps").arg(metrics_.fps(), 0, 'f', 1);
    if (!l.refusal().empty()) text = QString::fromStdString(l.refusal()) + " | " + text;
    QString readout = QString::fromStdString(l.clock_text() + "\n" + compare_view_.title(0) + "\n" + compare_view_.title(1));
    if (!l.refusal().empty()) readout += "\n" + QString::fromStdString(l.refusal());
    panel_->set_readout(readout);
  } else if (compare_) {
    text = (recording_note_.isEmpty() ? QString() : recording_note_ + " | ") + QString("compare %1 | t = %2 s | view %3 fps").arg(title_).arg(compare_->t, 0, 'f', 4).arg(metrics_.fps(), 0, 'f', 1);
    panel_->set_readout(QString::fromStdString(compare_view_.title(0) + "\n" + compare_view_.title(1)));
  } else if (replay_ && shown_) {
    text = (recording_note_.isEmpty() ? QString() : recording_note_ + " | ") + QString("replay %1 | t = %2 s | view %3 fps").arg(title_).arg(shown_->time_s, 0, 'f', 4).arg(metrics_.fps(), 0, 'f', 1);
    panel_->set_readout(QString::fromStdString(replay_->note()));
  }
  status_->setText(text);
}

void MainWindow::set_continuous_redraw(bool on) {
  continuous_ = on;
  view_->update();
}

bool MainWindow::save_screenshot(const QString& path) { return grab().save(path, "PNG"); }

void MainWindow::export_png() {
  const QString f = QFileDialog::getSaveFileName(this, "Export view", QDir::currentPath() + "/bedlab.png", "PNG (*.png)");
  if (!f.isEmpty() && !save_screenshot(f)) QMessageBox::warning(this, "bedlab", "Cannot write " + f);
}

}  // namespace bedlab::gui
