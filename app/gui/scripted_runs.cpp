#include "scripted_runs.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPushButton>
#include <QSlider>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "metrics/first_void.h"
#include "qt/control_panel.h"
#include "qt/live_compare.h"
#include "qt/main_window.h"
#include "views/image_stats.h"

namespace bedlab::gui {
namespace {
views::ImageStats stats_of(const QImage& img) {
  const QImage rgb = img.convertToFormat(QImage::Format_RGB888);
  return views::image_stats(rgb.constBits(), rgb.width(), rgb.height(), 3, std::size_t(rgb.bytesPerLine()));
}
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

// The first-void rule (core/metrics/first_void.h) fed with each new frame the window draws,
// timed from Play: the wall time at which the first void is on screen, and that frame.
struct FirstVoidWatch {
  FirstVoidDetector rule;
  QElapsedTimer since_play;
  std::shared_ptr<const Frame> last;  // the frame fed last (each frame is fed once)
  std::optional<double> wall_s, sim_s, u_m_per_s;

  void drawn(const std::shared_ptr<const Frame>& f) {
    if (!f || f == last || wall_s) return;
    last = f;
    const auto p = f->diagnostics.find("bubble_present"), a = f->diagnostics.find("bubble_area_fraction");
    if (p == f->diagnostics.end() || a == f->diagnostics.end()) return;
    if (rule.add({f->time_s, p->second, a->second})) {
      wall_s = since_play.nsecsElapsed() * 1e-9;
      sim_s = f->time_s;
      u_m_per_s = f->inlet_velocity_m_per_s;
    }
  }
  // "first void W s wall after Play (t = T s simulated, U = U m/s)" or "no void within W s wall after Play".
  void print() const {
    if (wall_s)
      std::printf("first void %.2f s wall after Play (t = %.4f s simulated, U = %.3f m/s)", *wall_s, *sim_s, *u_m_per_s);
    else
      std::printf("no void within %.1f s wall after Play", since_play.nsecsElapsed() * 1e-9);
  }
};
}  // namespace

void schedule_movie_export_and_quit(MainWindow& w, const QString& file) {
  QTimer::singleShot(300, &w, [&w, file] {
    int rc = 0;
    try {
      const std::size_t n = w.export_movie(file);
      std::printf("movie: %zu frames -> %s\n", n, file.toUtf8().constData());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "movie: %s\n", e.what());
      rc = 1;
    }
    std::fflush(stdout);
    QApplication::exit(rc);
  });
}

void schedule_screenshot_and_quit(MainWindow& w, const QString& file, double after_s) {
  QTimer::singleShot(int(after_s * 1000), &w, [&w, file] {
    int rc = 0;
    if (!file.isEmpty()) {
      if (w.save_screenshot(file)) {
        std::printf("screenshot: %s", file.toUtf8().constData());
        // What is on screen: simulated time and the bubble metric of the shown frame.
        auto print = [](const Frame& f) {
          std::printf("t = %.4f s, U = %.3f m/s", f.time_s, f.inlet_velocity_m_per_s);
          for (const char* k : {"bubble_present", "bubble_area_fraction"})
            if (auto it = f.diagnostics.find(k); it != f.diagnostics.end()) std::printf(", %s = %.3g", k, it->second);
        };
        if (auto* l = w.live_compare()) {
          for (int i = 0; i < 2; ++i) {
            std::printf(i == 0 ? " (%s: " : "; %s: ", LiveCompare::kSideName[i]);
            print(*l->shown(i).frame);
            std::printf(", sim speed %.3g sim s per wall s", l->runner(i).latest()->stats.sim_speed);
          }
          std::printf(")");
        } else if (auto f = w.shown_frame()) {
          std::printf(" (");
          print(*f);
          std::printf(")");
        }
        std::printf("\n");
      } else { std::fprintf(stderr, "screenshot: cannot write %s\n", file.toUtf8().constData()); rc = 1; }
    }
    std::fflush(stdout);
    QApplication::exit(rc);
  });
}

void schedule_measurement(MainWindow& w, double seconds, bool solver_paused) {
  w.set_continuous_redraw(true);
  auto watch = std::make_shared<FirstVoidWatch>();
  QObject::connect(&w, &MainWindow::frame_drawn, &w, [&w, watch] { watch->drawn(w.shown_frame()); });
  watch->since_play.start();
  w.set_playing(!solver_paused);
  auto state = std::make_shared<std::pair<long long, QElapsedTimer>>();
  const double warmup_s = 2.0;
  QTimer::singleShot(int(warmup_s * 1000), &w, [&w, state, seconds, watch] {
    state->first = w.metrics().frames();
    state->second.start();
    auto* mover = new QTimer(&w);
    auto flip = std::make_shared<bool>(false);
    QObject::connect(mover, &QTimer::timeout, &w, [&w, flip] {
      *flip = !*flip;
      w.set_inlet_velocity(*flip ? 0.6 : 0.3);
    });
    mover->start(500);
    QTimer::singleShot(int(seconds * 1000), &w, [&w, state, mover, watch] {
      mover->stop();
      const double el = state->second.nsecsElapsed() * 1e-9;
      const long long frames = w.metrics().frames() - state->first;
      const auto& lat = w.metrics().latencies_ms();
      const auto snap = w.shown_snapshot();
      std::printf(
          "measure (solver %s): window %dx%d, %zu particles, view %.1f frames/s over %.1f s (draw %.1f ms/frame); "
          "slider-to-frame latency median %.0f ms, p90 %.0f ms, max %.0f ms (n = %zu); "
          "solver %.2f ms/step, %lld steps, sim speed %.3g sim s per wall s; ",
          snap && snap->stats.running ? "running" : "paused", w.width(), w.height(), w.shown_frame() ? w.shown_frame()->count() : 0, frames / el, el,
          w.metrics().mean_render_ms(), percentile(lat, 0.5), percentile(lat, 0.9),
          lat.empty() ? 0.0 : *std::max_element(lat.begin(), lat.end()), lat.size(),
          snap ? snap->stats.step_cost_ms : 0.0, snap ? snap->stats.steps : 0LL, snap ? snap->stats.sim_speed : 0.0);
      watch->print();
      std::printf("\n");
      std::fflush(stdout);
      QApplication::exit(0);
    });
  });
}

void schedule_self_test(MainWindow& w, const QString& screenshot) {
  QTimer::singleShot(500, &w, [&w, screenshot] {
    auto* r = w.runner();
    if (!r) { std::printf("self-test: FAIL (no live run)\n"); QApplication::exit(1); return; }
    const double u0 = r->latest()->stats.inlet_velocity_m_per_s;
    const long long steps0 = r->latest()->stats.steps;
    w.panel()->play_button()->click();  // as a user would
    QSlider* s = w.panel()->u_slider();
    s->setValue(std::min(s->maximum(), s->value() + s->maximum() / 5));  // emits u_changed
    const double wanted = w.panel()->u();
    auto timer = std::make_shared<QElapsedTimer>();
    timer->start();
    auto* poll = new QTimer(&w);
    QObject::connect(poll, &QTimer::timeout, &w, [&w, poll, timer, u0, steps0, wanted, screenshot] {
      const auto p = w.runner()->latest();
      const bool u_ok = std::abs(p->stats.inlet_velocity_m_per_s - wanted) < 1e-9;
      const bool moving = p->stats.steps > steps0 + 5;
      if (!(u_ok && moving) && timer->elapsed() < 20000) return;
      poll->stop();
      const QImage img = w.grab().toImage();
      if (!screenshot.isEmpty()) img.save(screenshot, "PNG");
      const auto st = stats_of(img);
      const bool pic_ok = views::looks_rendered(st);
      const bool pass = u_ok && moving && pic_ok;
      std::printf("self-test: solver U %.4f -> %.4f m/s (slider %.4f), steps %lld -> %lld, "
                  "picture %dx%d stddev %.1f, %zu colours: %s\n",
                  u0, p->stats.inlet_velocity_m_per_s, wanted, steps0, p->stats.steps, img.width(), img.height(),
                  st.max_stddev(), st.distinct_colours, pass ? "PASS" : "FAIL");
      std::fflush(stdout);
      QApplication::exit(pass ? 0 : 1);
    });
    poll->start(50);
  });
}

}  // namespace bedlab::gui
