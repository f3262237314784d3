#include "qt/control_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include "scene/quality_presets.h"

namespace bedlab::gui {
namespace {
QPushButton* button(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setToolTip(tip);
  b->setFocusPolicy(Qt::NoFocus);  // keep Space for the play/pause shortcut
  return b;
}
}  // namespace

ControlPanel::ControlPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);

  live_box_ = new QGroupBox("Run", this);
  auto* live = new QVBoxLayout(live_box_);
  scenes_ = new QComboBox(live_box_);
  scenes_->setObjectName("scenePicker");
  live->addWidget(scenes_);
  u_label_ = new QLabel("U = 0.000 m/s", live_box_);
  live->addWidget(u_label_);
  u_slider_ = new QSlider(Qt::Horizontal, live_box_);
  u_slider_->setObjectName("uSlider");
  u_slider_->setRange(0, kUTicks);
  u_slider_->setPageStep(kUTicks / 20);
  u_slider_->setToolTip("Inlet gas velocity U: applied to the running solver at its next step");
  live->addWidget(u_slider_);
  auto* buttons = new QHBoxLayout;
  play_ = button("Play", "Play / pause (Space)", live_box_);
  play_->setObjectName("playButton");
  play_->setCheckable(true);
  step_ = button("Step", "One solver step (paused)", live_box_);
  reset_ = button("Reset", "Restart the scene (R)", live_box_);
  reset_->setObjectName("resetButton");
  step_->setObjectName("stepButton");
  buttons->addWidget(play_);
  buttons->addWidget(step_);
  buttons->addWidget(reset_);
  live->addLayout(buttons);
  auto* quality = new QHBoxLayout;
  quality->addWidget(new QLabel("Gas quality", live_box_));
  preset_ = new QComboBox(live_box_);
  preset_->setObjectName("qualityPreset");
  preset_->addItem("scene's own", QString());
  for (const auto& q : quality_presets()) preset_->addItem(q.name, QString(q.name));
  preset_->setToolTip("Quality preset of the gas model (settings from docs/accuracy-cost.md): restarts the gas on the "
                      "current packing");
  quality->addWidget(preset_, 1);
  live->addLayout(quality);
  layout->addWidget(live_box_);

  replay_box_ = new QGroupBox("Replay", this);
  auto* replay = new QVBoxLayout(replay_box_);
  scrub_label_ = new QLabel("snapshot 0 / 0", replay_box_);
  scrub_ = new QSlider(Qt::Horizontal, replay_box_);
  scrub_->setObjectName("timeScrubber");
  replay->addWidget(scrub_label_);
  replay->addWidget(scrub_);
  movie_ = button("Export movie…", "Render every snapshot and encode an MP4 with ffmpeg (as bedlab-cli movie)", replay_box_);
  movie_->setObjectName("movieButton");
  replay->addWidget(movie_);
  replay_box_->setVisible(false);
  layout->addWidget(replay_box_);

  auto* open = button("Open HDF5 run…", "Replay a saved run (bedlab-cli run … --out DIR)", this);
  layout->addWidget(open);

  readout_ = new QLabel(this);
  readout_->setObjectName("readout");
  readout_->setWordWrap(true);
  layout->addWidget(readout_);

  auto* view = new QGroupBox("View", this);
  auto* form = new QFormLayout(view);
  colour_ = new QComboBox(view);
  colour_->setObjectName("colourPicker");
  for (auto c : views::all_colour_by()) colour_->addItem(QString::fromStdString(views::label(c)), int(c));
  form->addRow("Colour by", colour_);
  slice_field_ = new QComboBox(view);
  for (auto f : views::all_slice_fields()) slice_field_->addItem(QString::fromStdString(views::label(f)), int(f));
  form->addRow("Gas slice", slice_field_);
  slice_pos_ = new QSlider(Qt::Horizontal, view);
  slice_pos_->setRange(0, 100);
  slice_pos_->setValue(50);
  form->addRow("Slice position", slice_pos_);
  cut_ = new QComboBox(view);
  cut_->setObjectName("cutPicker");
  cut_->addItem("outlines", int(views::CutStyle::Outline));
  cut_->addItem("solid discs", int(views::CutStyle::Disc));
  cut_->setToolTip("How the slice view draws the particles the plane cuts (circles of their cut radius)");
  form->addRow("Cut particles", cut_);
  clip_ = new QCheckBox("only mid-z third", view);
  form->addRow("Clip", clip_);
  slice3d_ = new QCheckBox("gas plane in 3-D view", view);
  form->addRow("", slice3d_);
  auto* cams = new QHBoxLayout;
  for (auto c : views::all_cameras()) {
    auto* b = button(QString::fromStdString(views::to_string(c)), "Camera preset", view);
    connect(b, &QPushButton::clicked, this, [this, c] { emit camera_clicked(c); });
    cams->addWidget(b);
  }
  form->addRow("Camera", cams);
  layout->addWidget(view);

  auto* exp = button("Export PNG…", "Save the current window as PNG", this);
  layout->addWidget(exp);
  layout->addStretch(1);

  connect(preset_, &QComboBox::activated, this, [this](int i) {
    const QString name = preset_->itemData(i).toString();
    if (!name.isEmpty()) emit preset_chosen(name);
  });
  connect(scenes_, &QComboBox::activated, this, [this](int i) { emit scene_chosen(scenes_->itemData(i).toString()); });
  connect(u_slider_, &QSlider::valueChanged, this, [this](int v) {
    const double u = u_max_ * v / kUTicks;
    u_label_->setText(QString("U = %1 m/s").arg(u, 0, 'f', 3));
    emit u_changed(u);
  });
  connect(play_, &QPushButton::toggled, this, [this](bool on) {
    play_->setText(on ? "Pause" : "Play");
    emit play_toggled(on);
  });
  connect(step_, &QPushButton::clicked, this, &ControlPanel::step_clicked);
  connect(reset_, &QPushButton::clicked, this, &ControlPanel::reset_clicked);
  connect(open, &QPushButton::clicked, this, &ControlPanel::open_file_requested);
  connect(exp, &QPushButton::clicked, this, &ControlPanel::export_clicked);
  connect(scrub_, &QSlider::valueChanged, this, [this](int i) {
    scrub_label_->setText(QString("snapshot %1 / %2").arg(i + 1).arg(scrub_->maximum() + 1));
    emit scrub_changed(i);
  });
  connect(movie_, &QPushButton::clicked, this, &ControlPanel::movie_clicked);
  for (QComboBox* c : {colour_, slice_field_, cut_})
    connect(c, &QComboBox::currentIndexChanged, this, &ControlPanel::view_options_changed);
  connect(slice_pos_, &QSlider::valueChanged, this, &ControlPanel::view_options_changed);
  for (QCheckBox* c : {clip_, slice3d_}) connect(c, &QCheckBox::toggled, this, &ControlPanel::view_options_changed);
  setMinimumWidth(260);
}

void ControlPanel::set_scenes(const QStringList& paths, const QString& current) {
  scenes_->clear();
  for (const QString& p : paths) scenes_->addItem(QFileInfo(p).completeBaseName(), p);
  const int i = scenes_->findData(current);
  scenes_->setCurrentIndex(i);  // -1 (none shown) when `current` is not one of them
}

void ControlPanel::set_live_beds(int beds) {
  const bool two = beds == 2;
  step_->setToolTip(two ? "Both beds on to their next meeting point (0.5 ms of simulated time)" : "One solver step (paused)");
  reset_->setToolTip(two ? "Restart both scenes, keeping U (R)" : "Restart the scene (R)");
  play_->setToolTip(two ? "Play / pause both beds (Space)" : "Play / pause (Space)");
}

void ControlPanel::set_u_range(double max_m_per_s) { u_max_ = max_m_per_s > 0 ? max_m_per_s : 1.0; }

void ControlPanel::set_u(double u) {
  const QSignalBlocker block(u_slider_);
  u_slider_->setValue(int(std::lround(u / u_max_ * kUTicks)));
  u_label_->setText(QString("U = %1 m/s").arg(u, 0, 'f', 3));
}

double ControlPanel::u() const { return u_max_ * u_slider_->value() / kUTicks; }

void ControlPanel::set_playing(bool playing) {
  const QSignalBlocker block(play_);
  play_->setChecked(playing);
  play_->setText(playing ? "Pause" : "Play");
}

void ControlPanel::set_readout(const QString& text) { readout_->setText(text); }

void ControlPanel::set_replay(bool replay, int count) {
  live_box_->setVisible(!replay);
  replay_box_->setVisible(replay);
  const QSignalBlocker block(scrub_);
  scrub_->setRange(0, std::max(0, count - 1));
  scrub_->setValue(0);
  scrub_label_->setText(QString("snapshot 1 / %1").arg(count));
}

void ControlPanel::set_scrub_index(int i) { scrub_->setValue(i); }

void ControlPanel::set_slice_position_enabled(bool on, const QString& why) {
  slice_pos_->setEnabled(on);
  slice_pos_->setToolTip(why);
}

void ControlPanel::apply_to(views::ViewOptions& o, double slice_extent_m) const {
  o.colour_by = views::ColourBy(colour_->currentData().toInt());
  o.slice_field = views::SliceField(slice_field_->currentData().toInt());
  o.clip_to_slab = clip_->isChecked();
  o.slice_in_3d = slice3d_->isChecked();
  o.cut_style = views::CutStyle(cut_->currentData().toInt());
  if (slice_pos_->isEnabled() && slice_pos_->value() != 50)
    o.slice_position_m = slice_extent_m * slice_pos_->value() / 100.0;
  else
    o.slice_position_m.reset();
}

void ControlPanel::set_presets_enabled(bool on) {
  preset_->setEnabled(on);
  if (!on) preset_->setCurrentIndex(0);
}

}  // namespace bedlab::gui
