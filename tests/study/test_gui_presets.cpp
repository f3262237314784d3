// The GUI's gas quality presets for real (xvfb-run via CTest): the main window on an LBM scene,
// running; the "Gas quality" picker is switched to draft, then accurate. Checks: the solver's
// lattice follows the preset (nodes across x = box / (d / N), analytic), the packing carries over
// (paused: positions bitwise equal before and after, step count kept), the run goes on, and the
// readout shows the cost live: solver ms per step and simulated seconds per wall second.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QSurfaceFormat>
#include <QTest>

#include <cmath>

#include "qt/control_panel.h"
#include "qt/gl_surface_format.h"
#include "qt/main_window.h"

using namespace bedlab;

namespace {
constexpr double kD = 0.9e-3, kBoxX = 0.009;  // teach-convection: 9 mm wide, d = 0.9 mm

void switch_preset(gui::MainWindow& w, const QString& name, double N) {
  SCOPED_TRACE(name.toStdString());
  w.set_playing(false);
  auto* r = w.runner();
  ASSERT_TRUE(r->wait_applied(r->pause(), std::chrono::seconds(30)));
  const auto before = r->latest();
  QComboBox* pick = w.panel()->preset_picker();
  ASSERT_TRUE(pick->isEnabled());
  const int i = pick->findData(name);
  ASSERT_GE(i, 0);
  pick->setCurrentIndex(i);
  emit pick->activated(i);  // what a user's choice in the list emits
  ASSERT_EQ(w.quality_preset(), name);
  ASSERT_TRUE(QTest::qWaitFor([&] {
    auto p = r->latest();
    return p->frame && p->frame->slice && p->frame->slice->nu == std::lround(kBoxX / (kD / N));
  }, 60000)) << "lattice nodes across x: " << r->latest()->frame->slice->nu;
  const auto after = r->latest();
  EXPECT_EQ(after->stats.steps, before->stats.steps);  // paused: the packing is carried over
  ASSERT_EQ(after->frame->pos.size(), before->frame->pos.size());
  EXPECT_EQ(after->frame->pos, before->frame->pos);
  EXPECT_TRUE(after->stats.error.empty()) << after->stats.error;
  // The run goes on with the new gas.
  w.set_playing(true);
  const long long s0 = after->stats.steps;
  ASSERT_TRUE(QTest::qWaitFor([&] { return r->latest()->stats.steps > s0 + 20; }, 60000));
  EXPECT_TRUE(std::isfinite(r->latest()->frame->diagnostics.at("pressure_drop_Pa")));
}
}  // namespace

TEST(GuiPresets, SwitchingPresetRestartsTheGasOnTheCurrentPacking) {
  gui::MainWindow w;
  w.load_scene(QString(BEDLAB_SCENES_DIR) + "/teach-convection.json", {"particles.count=150", "gui.recording=[]"});
  ASSERT_NE(w.runner(), nullptr);
  w.resize(1280, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  w.set_playing(true);
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.runner()->latest()->stats.steps > 50; }, 60000));
  switch_preset(w, "draft", 4);
  switch_preset(w, "accurate", 8);
  // Cost shown live: the readout carries the runner's sim speed and ms per step, both > 0.
  ASSERT_TRUE(QTest::qWaitFor([&] {
    const auto& st = w.shown_snapshot() ? w.shown_snapshot()->stats : runner::RunnerStats{};
    return st.sim_speed > 0 && st.step_cost_ms > 0;
  }, 30000));
  QTest::qWait(1200);  // the readout refreshes every 0.5 s
  const QString text = w.panel()->findChild<QLabel*>("readout")->text();
  EXPECT_TRUE(text.contains("sim s per wall s")) << text.toStdString();
  EXPECT_TRUE(text.contains("ms/step")) << text.toStdString();
  EXPECT_TRUE(text.contains("gas quality: accurate")) << text.toStdString();
  std::printf("readout:\n%s\n", text.toStdString().c_str());
}

TEST(GuiPresets, DisabledForASceneWithoutGas) {
  gui::MainWindow w;
  w.load_scene(QString(BEDLAB_SCENES_DIR) + "/demo-settle.json", {"particles.count=100"});
  EXPECT_FALSE(w.panel()->preset_picker()->isEnabled());
  EXPECT_EQ(w.apply_quality_preset("draft"), 0u);  // nothing to change: no command posted
}

int main(int argc, char** argv) {
  bedlab::gui::set_vtk_default_surface_format();
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
