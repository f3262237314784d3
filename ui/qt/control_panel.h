// The GUI's control panel: scene preset, live U slider, play/pause/step/reset, speed readout,
// colour-by, slice field and position, cut-particle style, camera presets, replay scrubber with
// movie export, PNG export, and the gas
// model's quality preset (draft / standard / accurate, core/scene/quality_presets.h).
// Emits signals only; MainWindow connects them to the runner and the views.
#pragma once
#include <QWidget>

#include "views/view_options.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace bedlab::gui {

class ControlPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ControlPanel(QWidget* parent = nullptr);

  void set_scenes(const QStringList& paths, const QString& current);
  // Tooltips of Play / Step / Reset for one live bed or two (bedlab --compare-live).
  void set_live_beds(int beds);
  void set_u_range(double max_m_per_s);
  void set_u(double u_m_per_s);  // moves the slider without emitting u_changed
  double u() const;
  void set_playing(bool playing);
  void set_readout(const QString& text);
  // Replay mode: the scrubber over `count` snapshots replaces the live controls.
  void set_replay(bool replay, int count);
  void set_scrub_index(int i);
  void set_slice_position_enabled(bool on, const QString& why);

  QSlider* u_slider() { return u_slider_; }
  QPushButton* play_button() { return play_; }
  QSlider* scrubber() { return scrub_; }
  QComboBox* colour_picker() { return colour_; }
  QComboBox* cut_picker() { return cut_; }
  QComboBox* preset_picker() { return preset_; }
  // Enabled only for a live scene with a gas model (presets change only the gas settings).
  void set_presets_enabled(bool on);

 signals:
  void scene_chosen(const QString& path);
  void open_file_requested();
  void play_toggled(bool play);
  void step_clicked();
  void reset_clicked();
  void u_changed(double u_m_per_s);
  void view_options_changed();
  void camera_clicked(bedlab::views::CameraPreset p);
  void export_clicked();
  void movie_clicked();
  void scrub_changed(int index);
  void preset_chosen(const QString& name);  // "draft", "standard", "accurate"

 public:
  // Current view choices (colour-by, slice field/position, clip, slice-in-3d).
  void apply_to(views::ViewOptions& o, double slice_extent_m) const;

 private:
  QComboBox* scenes_;
  QComboBox* preset_;
  QSlider* u_slider_;
  QLabel* u_label_;
  QPushButton *play_, *step_, *reset_;
  QLabel* readout_;
  QComboBox *colour_, *slice_field_, *cut_;
  QPushButton* movie_;
  QSlider* slice_pos_;
  QCheckBox *clip_, *slice3d_;
  QSlider* scrub_;
  QLabel* scrub_label_;
  QWidget *live_box_, *replay_box_;
  double u_max_ = 1.0;
  static constexpr int kUTicks = 1000;
};

}  // namespace bedlab::gui
