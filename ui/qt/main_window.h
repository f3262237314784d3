// bedlab's main window: the 3-D particle view and the gas-slice view side by side (one VTK
// widget, two viewports), the live pressure-drop chart below, the control panel at the right,
// per-step cost and speeds in the status bar. Live mode drives a SolverRunner (the solver in its
// own thread); replay mode shows a saved HDF5 run with a time scrubber; the two compare modes
// draw two beds side by side (views::CompareScene): two saved runs under one scrubber, or two
// scenes live on two locked solver threads under one U slider (qt/live_compare.h).
#pragma once
#include <QMainWindow>
#include <memory>

#include "qt/view_metrics.h"
#include "runner/solver_runner.h"
#include "scene/scene.h"
#include "views/bed_scene.h"
#include "views/chart_scene.h"
#include "views/compare_scene.h"
#include "views/view_options.h"

class QLabel;
class QTimer;

namespace bedlab::gui {

class ControlPanel;
class LiveCompare;
class ReplaySource;
class VtkViewWidget;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Live run of `factory` (a scene's Simulation, or a test stepper). `u_max` sets the slider
  // range. Throws what the factory throws (InputError for a bad scene).
  void start_live(runner::StepperFactory factory, const QString& title, double u_max_m_per_s);
  // Loads a scene file (resources/scenes/*.json) and starts it live, paused.
  void load_scene(const QString& path, const std::vector<std::string>& overrides = {});
  void open_replay(const QString& h5_path);
  // A scene whose gui.recording names recordings: replays the one, or compares the two, shows
  // gui.recording_note and returns true. False (the scene is to run live) when it names none or
  // one is missing (then a hint says so).
  bool open_recording(const Scene& scene);
  const QString& recording_note() const { return recording_note_; }
  // Two saved runs side by side (run directories or snapshots.h5), one clock and one
  // scrubber over both (views/compare_scene.h). Throws InputError naming the run.
  void open_compare(const QString& run_a, const QString& run_b);
  // Two scene files run live side by side (each with `overrides`), one U slider, one clock,
  // play/pause/step/reset on both (qt/live_compare.h). Throws InputError naming the scene file.
  void open_compare_live(const QString& scene_a, const QString& scene_b, const std::vector<std::string>& overrides = {});
  bool comparing() const { return compare_ || live_compare_; }
  const views::CompareScene* compare_scene() const;
  LiveCompare* live_compare() { return live_compare_.get(); }
  // Replay / compare: renders every snapshot in the view and encodes `path` (MP4, ffmpeg).
  // Returns the number of frames written; throws on an encoder error.
  std::size_t export_movie(const QString& path, double fps = 20);
  void set_scene_list(const QStringList& paths, const QString& current);

  void set_playing(bool play);
  // One line over the 3-D view until the first Play (e.g. how to start the default scene).
  void set_hint(const QString& line);
  void set_inlet_velocity(double u);  // as if the slider moved
  // Quality preset of the gas model ("draft", "standard", "accurate"; core/scene/quality_presets.h):
  // posts one set_parameter command that rebuilds the gas model with the preset's settings on
  // the current packing (particle state, time and step carry over). Returns the command's
  // sequence number, 0 if there is no live scene with a gas model or the name is unknown.
  std::uint64_t apply_quality_preset(const QString& name);
  QString quality_preset() const { return preset_; }
  bool save_screenshot(const QString& path);  // the whole window, PNG
  // Redraw continuously (re-uploading the particles each time) instead of on new frames only:
  // what --measure-fps uses to measure the view's drawing rate.
  void set_continuous_redraw(bool on);

  runner::SolverRunner* runner() { return runner_.get(); }
  ControlPanel* panel() { return panel_; }
  VtkViewWidget* view_widget() { return view_; }
  const ViewMetrics& metrics() const { return metrics_; }
  std::shared_ptr<const Frame> shown_frame() const { return shown_; }
  // The runner's snapshot currently on screen (null in replay mode).
  std::shared_ptr<const runner::Published> shown_snapshot() const { return shown_snap_; }

 signals:
  void frame_drawn();

 private:
  void poll_runner();
  void refresh_chart();
  void refresh_status();
  void show_frame(std::shared_ptr<const Frame> f);
  void view_options_changed();
  void export_png();
  void export_movie_dialog();
  void show_index(int i);  // replay / compare scrubber position
  void refresh_compare_ranges();
  void choose_replay_file();
  void stop_live();
  void reset_live();  // Reset button / R: the live scene(s) afresh, keeping the slider's U

  VtkViewWidget* view_ = nullptr;
  VtkViewWidget* chart_view_ = nullptr;
  ControlPanel* panel_ = nullptr;
  QLabel* status_ = nullptr;
  QTimer *poll_timer_, *chart_timer_, *status_timer_, *replay_timer_;
  views::BedScene scene_;
  views::ChartScene chart_;
  views::ViewOptions opts_;
  std::unique_ptr<runner::SolverRunner> runner_;
  std::unique_ptr<Scene> live_scene_;  // the scene load_scene started (null for a test stepper)
  QString preset_;                     // last quality preset applied ("" = the scene's own)
  QString recording_note_;             // gui.recording_note of the recording on show
  std::unique_ptr<ReplaySource> replay_;
  struct Compare;
  std::unique_ptr<Compare> compare_;
  std::unique_ptr<LiveCompare> live_compare_;
  // What both compare modes draw into view_ (instead of scene_).
  views::CompareScene compare_view_;
  views::Layout compare_layout_ = views::Layout::SideBySide;
  bool compare_attached_ = false;
  std::shared_ptr<const Frame> shown_;
  std::shared_ptr<const runner::Published> shown_snap_, pending_snap_;
  bool continuous_ = false;
  bool chart_is_dp_ = true;  // false: the chart shows the bed height (no gas)
  bool scene_dirty_ = false, camera_pending_ = false, slice_movable_ = true;
  views::CameraPreset camera_request_ = views::CameraPreset::Front;
  std::uint64_t seen_serial_ = 0, history_cursor_ = 0, history_generation_ = 0;
  views::Series dp_series_;
  ViewMetrics metrics_;
  QString title_;
  QString hint_;
};

}  // namespace bedlab::gui
