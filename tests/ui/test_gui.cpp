// The GUI for real (run under xvfb-run by CTest): the main window on the demo scene with the
// real solver thread, driven with Qt Test like a user: press Play, move the U slider with the
// keyboard, drag the 3-D view, switch colour-by, press Space. Checks the running solver's U,
// that steps advance, that the picture is not blank and that the camera moved. The compare
// modes: two saved runs under one scrubber, and two scenes live under one slider and one clock.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTest>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include "qt/control_panel.h"
#include "common/errors.h"
#include "qt/gl_surface_format.h"
#include "qt/live_compare.h"
#include "qt/main_window.h"
#include "qt/vtk_view_widget.h"
#include "io/hdf5_snapshots.h"
#include "io/recording.h"
#include "synthetic_frame.h"
#include "views/compare_scene.h"
#include "views/image_stats.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace bedlab;

namespace {
views::ImageStats stats_of(const QImage& img) {
  const QImage rgb = img.convertToFormat(QImage::Format_RGB888);
  return views::image_stats(rgb.constBits(), rgb.width(), rgb.height(), 3, std::size_t(rgb.bytesPerLine()));
}
void drag(QWidget* w, QPoint from, QPoint to) {
  QMouseEvent press(QEvent::MouseButtonPress, from, w->mapToGlobal(from), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(w, &press);
  for (int i = 1; i <= 10; ++i) {
    const QPoint p = from + (to - from) * i / 10;
    QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &move);
  }
  QMouseEvent release(QEvent::MouseButtonRelease, to, w->mapToGlobal(to), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(w, &release);
}
}  // namespace

TEST(Gui, SliderPlayAndMouseDriveTheRunningSolver) {
  gui::MainWindow w;
  w.load_scene(QString(BEDLAB_UI_SCENES) + "/demo-settle.json", {"particles.count=400"});
  ASSERT_NE(w.runner(), nullptr);
  w.resize(1280, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const double u0 = w.runner()->latest()->stats.inlet_velocity_m_per_s;

  QTest::mouseClick(w.panel()->play_button(), Qt::LeftButton);
  QSlider* slider = w.panel()->u_slider();
  slider->setFocus();
  for (int i = 0; i < 4; ++i) QTest::keyClick(slider, Qt::Key_PageUp);
  const double wanted = w.panel()->u();
  EXPECT_EQ(slider->value(), 4 * slider->pageStep());  // from 0 (the demo has no gas)
  ASSERT_GT(wanted, u0);
  // the solver thread applies the new U at its next step boundary
  ASSERT_TRUE(QTest::qWaitFor([&] {
    const auto p = w.runner()->latest();
    return std::abs(p->stats.inlet_velocity_m_per_s - wanted) < 1e-12 && p->stats.steps > 10;
  }, 30000));
  EXPECT_TRUE(w.runner()->latest()->stats.running);
  EXPECT_DOUBLE_EQ(w.runner()->latest()->frame->inlet_velocity_m_per_s, wanted);
  // the screen has caught up with a frame carrying the new U
  ASSERT_TRUE(QTest::qWaitFor([&] {
    auto f = w.shown_frame();
    return f && std::abs(f->inlet_velocity_m_per_s - wanted) < 1e-12 && w.metrics().frames() > 3;
  }, 10000));

  const QImage whole = w.grab().toImage();
  EXPECT_TRUE(views::looks_rendered(stats_of(whole)));
  const QImage gl = w.view_widget()->grabFramebuffer();  // the VTK part alone
  const auto s = stats_of(gl);
  EXPECT_TRUE(views::looks_rendered(s)) << "stddev " << s.max_stddev() << ", colours " << s.distinct_colours;
  whole.save("gui_driven.png");

  // left drag in the 3-D (left) half rotates its camera
  {
    double before[3], after[3];
    auto* win = w.view_widget();
    const QPoint c(win->width() / 4, win->height() / 2);
    const long long frames = w.metrics().frames();
    // The first renderer of the view is the 3-D one (side-by-side layout).
    vtkRenderer* ren = vtkRenderer::SafeDownCast(win->render_window()->GetRenderers()->GetItemAsObject(0));
    ASSERT_NE(ren, nullptr);
    ren->GetActiveCamera()->GetPosition(before);
    drag(win, c, c + QPoint(120, 40));
    EXPECT_TRUE(QTest::qWaitFor([&] { return w.metrics().frames() > frames + 1; }, 5000));
    ren->GetActiveCamera()->GetPosition(after);
    const double moved = std::abs(after[0] - before[0]) + std::abs(after[1] - before[1]) + std::abs(after[2] - before[2]);
    EXPECT_GT(moved, 1e-6);
  }

  // colour-by picker: the view redraws
  const long long frames = w.metrics().frames();
  w.panel()->colour_picker()->setCurrentIndex(1);
  EXPECT_TRUE(QTest::qWaitFor([&] { return w.metrics().frames() > frames; }, 5000));

  // Space pauses (shortcuts need the window active; there is no window manager under Xvfb)
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(w.view_widget(), Qt::Key_Space);
  EXPECT_TRUE(QTest::qWaitFor([&] { return !w.runner()->latest()->stats.running; }, 10000));
  EXPECT_FALSE(w.panel()->play_button()->isChecked());
}

TEST(Gui, CompareShowsTwoBedsUnderOneClockAndOneScrubber) {
  // Two saved runs (HDF5, as bedlab-cli writes them): 5 snapshots of a CFD-DEM bed and 3 of an
  // LBM-DEM bed at other times; the scrubber runs over the union of their times.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("bedlab_gui_compare_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  {
    SnapshotWriter a((dir / "a" / "snapshots.h5").string(), Json{{"name", "bubbles"}}, Json::object());
    for (int k = 0; k < 5; ++k) {
      Frame f = synth::synthetic_frame(1200, 0.1 * k, 0.3);
      f.diagnostics["bubble_area_fraction"] = 0.02 * k;
      f.diagnostics["convection_index_m_per_s"] = 0.001;
      a.write(f);
    }
    SnapshotWriter b((dir / "b" / "snapshots.h5").string(), Json{{"name", "convection"}}, Json::object());
    for (int k = 0; k < 3; ++k) {
      Frame f = synth::synthetic_frame(900, 0.05 + 0.2 * k, 0.3);
      f.method = "lbm-dem";
      for (std::size_t i = 0; i < f.count(); ++i) f.vel[3 * i + 1] *= -1;
      f.diagnostics["bubble_area_fraction"] = 0;
      f.diagnostics["convection_index_m_per_s"] = 0.004 * k;
      b.write(f);
    }
  }
  gui::MainWindow w;
  w.open_compare(QString::fromStdString((dir / "a").string()), QString::fromStdString((dir / "b" / "snapshots.h5").string()));
  w.resize(1400, 900);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.comparing());
  const views::CompareScene* cs = w.compare_scene();
  ASSERT_NE(cs, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !cs->clock_text().empty(); }, 10000));
  EXPECT_EQ(cs->clock_text(), "t = 0.000 s");
  EXPECT_EQ(cs->title(0), "CFD-DEM   U = 0.300 m/s   (bubbles)");
  EXPECT_EQ(cs->title(1), "LBM-DEM   U = 0.300 m/s   (convection)");
  EXPECT_EQ(w.panel()->scrubber()->maximum() + 1, 8);  // 5 + 3 distinct times

  // Two beds drawn: each half of the view is a picture, and they differ.
  const QImage gl = w.view_widget()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  const QImage left = gl.copy(0, 0, gl.width() / 2, gl.height()), right = gl.copy(gl.width() / 2, 0, gl.width() / 2, gl.height());
  EXPECT_TRUE(views::looks_rendered(stats_of(left)));
  EXPECT_TRUE(views::looks_rendered(stats_of(right)));
  const auto d = views::rms_difference(left.constBits(), right.constBits(), left.width(), left.height(), 3,
                                       std::size_t(left.bytesPerLine()), std::size_t(right.bytesPerLine()));
  EXPECT_GT(std::max({d[0], d[1], d[2]}), 5.0);
  EXPECT_EQ(const_cast<views::CompareScene*>(cs)->bed(0).particles_drawn(), 1200u);
  EXPECT_EQ(const_cast<views::CompareScene*>(cs)->bed(1).particles_drawn(), 900u);
  gl.save("gui_compare.png");

  // One scrubber drives one clock: the last position shows t = 0.45 s (the union's last time),
  // both beds at their snapshot nearest that time.
  w.panel()->set_scrub_index(w.panel()->scrubber()->maximum());
  ASSERT_TRUE(QTest::qWaitFor([&] { return cs->clock_text() == "t = 0.450 s"; }, 10000));
  w.grab();
  // The first run ends at 0.4 s: its title says the bed stays at that snapshot; the second's does not.
  EXPECT_EQ(cs->title(0), "CFD-DEM   U = 0.300 m/s   (bubbles)   [ends at t = 0.400 s]");
  EXPECT_EQ(cs->title(1), "LBM-DEM   U = 0.300 m/s   (convection)");
  EXPECT_FALSE(const_cast<views::CompareScene*>(cs)->bed(0).time_text_shown());
  fs::remove_all(dir);
}

TEST(Gui, CompareLiveRunsTwoScenesUnderOneSliderAndOneClock) {
  // The shipped pair (free-slip against no-slip gas walls), 300 particles each, live on two
  // solver threads: one U slider, one clock, Play/Pause on both, both beds drawn.
  const QString dir = QString(BEDLAB_UI_SCENES);
  gui::MainWindow w;
  w.open_compare_live(dir + "/teach-bubbles.json", dir + "/teach-bubbles-no-slip.json", {"particles.count=300"});
  gui::LiveCompare* live = w.live_compare();
  ASSERT_NE(live, nullptr);
  ASSERT_TRUE(w.comparing());
  EXPECT_EQ(w.runner(), nullptr);  // no single-bed runner in this mode
  w.resize(1400, 900);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const double dt = live->runner(0).latest()->stats.dt_s;  // the scenes' DEM step, 1.8e-5 s
  ASSERT_NEAR(dt, 1.8e-5, 1e-7);
  ASSERT_DOUBLE_EQ(live->runner(1).latest()->stats.dt_s, dt);

  // One slider: both scenes start at 0.5 m/s; PageUp x2 on the 0..1 m/s slider gives 0.6 m/s,
  // and both runners run with that value.
  EXPECT_DOUBLE_EQ(w.panel()->u(), 0.5);
  QTest::mouseClick(w.panel()->play_button(), Qt::LeftButton);
  QSlider* slider = w.panel()->u_slider();
  slider->setFocus();
  QTest::keyClick(slider, Qt::Key_PageUp);
  QTest::keyClick(slider, Qt::Key_PageUp);
  const double wanted = w.panel()->u();
  ASSERT_NEAR(wanted, 0.6, 1e-12);
  auto both = [&](auto pred) { return pred(*live->runner(0).latest()) && pred(*live->runner(1).latest()); };
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return both([&](const runner::Published& p) {
      return p.stats.inlet_velocity_m_per_s == wanted && p.frame->inlet_velocity_m_per_s == wanted &&
             p.frame->time_s > 4 * gui::LiveCompare::kMeetEvery_s;
    });
  }, 120000));
  // Both advanced; one clock: the solver threads are within one meeting interval (the frame
  // interval, 0.5 ms) plus one DEM step of each other, and every pair of frames drawn while
  // they run is at one time (equal step counts: the scenes have the same DEM step).
  int drawn = 0, unequal = 0;
  const auto conn = QObject::connect(&w, &gui::MainWindow::frame_drawn, [&] {
    ++drawn;
    if (live->shown(0).frame->step != live->shown(1).frame->step) ++unequal;
  });
  const long long steps_before = live->runner(0).steps_now();
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return drawn >= 10 && live->runner(0).steps_now() > steps_before + 200 && live->shown(0).frame->time_s > 0 &&
           live->shown(1).frame->time_s > 0;
  }, 120000));
  QObject::disconnect(conn);
  EXPECT_EQ(unequal, 0) << "of " << drawn << " frames drawn";
  const double t_runner0 = double(live->runner(0).steps_now()) * dt, t_runner1 = double(live->runner(1).steps_now()) * dt;
  EXPECT_LE(std::abs(t_runner0 - t_runner1), gui::LiveCompare::kMeetEvery_s + dt + 1e-12);
  EXPECT_LE(std::abs(live->shown(0).frame->time_s - live->shown(1).frame->time_s), gui::LiveCompare::kMeetEvery_s + dt + 1e-12);

  // Both beds drawn: each half of the view is a picture, with 300 particles each.
  const views::CompareScene* cs = w.compare_scene();
  ASSERT_NE(cs, nullptr);
  const QImage gl = w.view_widget()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  const QImage left = gl.copy(0, 0, gl.width() / 2, gl.height()), right = gl.copy(gl.width() / 2, 0, gl.width() / 2, gl.height());
  EXPECT_TRUE(views::looks_rendered(stats_of(left)));
  EXPECT_TRUE(views::looks_rendered(stats_of(right)));
  EXPECT_EQ(const_cast<views::CompareScene*>(cs)->bed(0).particles_drawn(), 300u);
  EXPECT_EQ(const_cast<views::CompareScene*>(cs)->bed(1).particles_drawn(), 300u);
  EXPECT_EQ(cs->title(0), "CFD-DEM   U = 0.600 m/s   (teach-bubbles)");
  EXPECT_EQ(cs->title(1), "CFD-DEM   U = 0.600 m/s   (teach-bubbles-no-slip)");
  // The metric tracks under each bed follow the run.
  const auto sides = live->sides();
  for (const auto& side : sides) {
    EXPECT_GE(side.bubbles.x.size(), 2u);
    EXPECT_GE(side.convection.x.size(), 2u);
  }
  w.grab().save("gui_compare_live.png");

  // Pause acts on both, and both stop at the same meeting point: equal step counts, the time a
  // multiple of 0.5 ms (to within the one DEM step that crosses it), one time on the clock.
  QTest::mouseClick(w.panel()->play_button(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return both([](const runner::Published& p) { return !p.stats.running; }); }, 60000));
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return live->shown(0).frame->step == live->runner(0).latest()->frame->step &&
           live->shown(1).frame->step == live->runner(1).latest()->frame->step;
  }, 10000)) << "shown steps " << live->shown(0).frame->step << ", " << live->shown(1).frame->step << "; runners at "
             << live->runner(0).latest()->frame->step << ", " << live->runner(1).latest()->frame->step;
  const auto a = live->runner(0).latest()->frame, b = live->runner(1).latest()->frame;
  EXPECT_EQ(a->step, b->step);
  const double k = std::floor(a->time_s / gui::LiveCompare::kMeetEvery_s + 1e-9);
  EXPECT_GE(k, 4);
  EXPECT_GE(a->time_s + 1e-12, k * gui::LiveCompare::kMeetEvery_s);
  EXPECT_LT(a->time_s, k * gui::LiveCompare::kMeetEvery_s + dt);
  char clock[64];
  std::snprintf(clock, sizeof clock, "t = %.4f s (both beds)", a->time_s);
  EXPECT_TRUE(QTest::qWaitFor([&] { return cs->clock_text() == clock; }, 10000)) << cs->clock_text() << " against " << clock;

  // A U both scenes refuse (above the Courant limit of their 0.72 ms fluid step, h_min eps_min /
  // dt_f with the 2.7 mm cells and eps_min 0.3): named field and range, for each bed; the runs
  // keep their U.
  w.set_inlet_velocity(25.0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->refusal().find("right bed") != std::string::npos; }, 10000));
  const std::string why = live->refusal();
  EXPECT_NE(why.find("left bed (teach-bubbles) refused U = 25.000 m/s"), std::string::npos) << why;
  EXPECT_NE(why.find("inlet_velocity_m_per_s"), std::string::npos) << why;
  const auto range = why.find("[0, ");
  ASSERT_NE(range, std::string::npos) << why;
  const double courant_cap = 2.7e-3 * 0.3 / (std::round(7.2e-4 / dt) * dt);
  EXPECT_NEAR(std::stod(why.substr(range + 4)), courant_cap, 1e-4 * courant_cap) << why;
  EXPECT_TRUE(both([&](const runner::Published& p) { return p.stats.inlet_velocity_m_per_s == wanted; }));
  w.set_inlet_velocity(wanted);  // an accepted value clears it
  ASSERT_TRUE(QTest::qWaitFor([&] { return live->refusal().empty(); }, 10000));

  // Step acts on both: each goes on to the next meeting point (0.5 ms on), and they stop there.
  const long long before = a->step;
  QTest::mouseClick(w.panel()->findChild<QPushButton*>("stepButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return both([&](const runner::Published& p) { return !p.stats.running && p.frame->step > before; });
  }, 60000));
  EXPECT_EQ(live->runner(0).latest()->frame->step, live->runner(1).latest()->frame->step);
  EXPECT_NEAR(live->runner(0).latest()->frame->time_s - a->time_s, gui::LiveCompare::kMeetEvery_s, dt);

  // Reset acts on both: back to t = 0, the slider's U kept.
  QTest::mouseClick(w.panel()->findChild<QPushButton*>("resetButton"), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] {
    return both([&](const runner::Published& p) {
      return p.stats.generation == 1 && p.frame->time_s == 0 && p.stats.inlet_velocity_m_per_s == wanted;
    });
  }, 60000));
}

TEST(Gui, CompareLiveNamesAMissingOrBadSceneFile) {
  const QString dir = QString(BEDLAB_UI_SCENES);
  const std::string missing = (std::filesystem::temp_directory_path() / "no-such-scene.json").string();
  const std::string bad = (std::filesystem::temp_directory_path() / ("bedlab_bad_scene_" + std::to_string(::getpid()) + ".json")).string();
  { std::ofstream(bad) << "{\"version\": 1, \"particles\": {\"count\": -5}}"; }
  gui::MainWindow w;
  for (const std::string& f : {missing, bad}) {
    try {
      w.open_compare_live(dir + "/teach-bubbles.json", QString::fromStdString(f), {"particles.count=100"});
      ADD_FAILURE() << "no error for " << f;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "SCENE_B");
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
    EXPECT_EQ(w.live_compare(), nullptr);
    EXPECT_FALSE(w.comparing());
  }
  std::filesystem::remove(bad);
}

TEST(Gui, SceneWithARecordingOpensItInsteadOfRunningLive) {
  // gui.recording: one compact recording is replayed, two are compared; the note is shown; a
  // missing recording falls back to the live scene with a hint naming the file.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("bedlab_gui_recording_" + std::to_string(::getpid()));
  fs::create_directories(dir / "runs");
  for (const char* name : {"a", "b"}) {
    const std::string run = (dir / "runs" / (std::string(name) + ".h5")).string();
    {
      SnapshotWriter w(run, Json{{"name", name}}, Json::object());
      for (int k = 0; k < 4; ++k) w.write(synth::synthetic_frame(500, 0.05 * k, 0.4));
    }
    write_recording(run, (dir / (std::string(name) + "-rec.h5")).string(), RecordingOptions{});
  }
  std::ifstream in(std::string(BEDLAB_UI_SCENES) + "/teach-bubbles.json");
  Json scene = Json::parse(in);
  auto write_scene = [&](const std::string& file, const Json& recording) {
    Json j = scene;
    j["gui"] = {{"recording", recording}, {"recording_note", "Recorded: the test pair; live it runs at 1e-4 sim s per wall s."}};
    std::ofstream((dir / file).string()) << j.dump(2);
    return QString::fromStdString((dir / file).string());
  };
  gui::MainWindow w;
  w.resize(1280, 800);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));

  w.load_scene(write_scene("one.json", Json::array({"a-rec.h5"})), {"particles.count=100"});
  EXPECT_EQ(w.runner(), nullptr) << "a scene with a recording must not start a live run";
  EXPECT_FALSE(w.comparing());
  EXPECT_EQ(w.panel()->scrubber()->maximum() + 1, 4);
  EXPECT_EQ(w.recording_note().toStdString(), "Recorded: the test pair; live it runs at 1e-4 sim s per wall s.");
  QLabel* status = w.findChild<QLabel*>("status");
  ASSERT_NE(status, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return status->text().contains("Recorded: the test pair"); }, 10000))
      << status->text().toStdString();

  w.load_scene(write_scene("two.json", Json::array({"a-rec.h5", "b-rec.h5"})), {"particles.count=100"});
  EXPECT_EQ(w.runner(), nullptr);
  ASSERT_TRUE(w.comparing());
  ASSERT_NE(w.compare_scene(), nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return status->text().contains("Recorded: the test pair"); }, 10000));

  // --set gui.recording=[] (an override) runs the scene live.
  w.load_scene(write_scene("live.json", Json::array({"a-rec.h5"})), {"particles.count=100", "gui.recording=[]"});
  EXPECT_NE(w.runner(), nullptr);
  EXPECT_TRUE(w.recording_note().isEmpty());

  w.load_scene(write_scene("missing.json", Json::array({"no-such-rec.h5"})), {"particles.count=100"});
  EXPECT_NE(w.runner(), nullptr) << "a missing recording falls back to the live scene";
  EXPECT_FALSE(w.comparing());
  w.set_playing(false);
  fs::remove_all(dir);
}

int main(int argc, char** argv) {
  bedlab::gui::set_vtk_default_surface_format();
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
