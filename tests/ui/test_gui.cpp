// The GUI for real (run under xvfb-run by CTest): the main window on the demo scene with the
// real solver thread, driven with Qt Test like a user: press Play, move the U slider with the
// keyboard, drag the 3-D view, switch colour-by, press Space. Checks the running solver's U,
// that steps advance, that the picture is not blank and that the camera moved.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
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
#include "qt/gl_surface_format.h"
#include "qt/main_window.h"
#include "qt/vtk_view_widget.h"
#include "io/hdf5_snapshots.h"
#include "synthetic_frame.h"
#include "views/compare_scene.h"
#include "views/image_stats.h"

#include <filesystem>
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
  EXPECT_FALSE(const_cast<views::CompareScene*>(cs)->bed(0).time_text_shown());
  fs::remove_all(dir);
}

int main(int argc, char** argv) {
  bedlab::gui::set_vtk_default_surface_format();
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
