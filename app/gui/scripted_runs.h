// Scripted GUI sessions: screenshot-and-quit, --measure-fps, --self-test.
#pragma once
#include <QString>

namespace bedlab::gui {

class MainWindow;

// Saves the window to `file` (if not empty) after `after_s` seconds, prints the shown frame's
// time and bubble metric, then quits.
void schedule_screenshot_and_quit(MainWindow& w, const QString& file, double after_s);
// Plays for `seconds` while redrawing continuously; moves the U slider twice a second;
// prints view fps, draw time, slider-to-frame latency and the wall time from Play to the first
// drawn frame in which the first-void rule (core/metrics/first_void.h) fires, with that frame's
// simulated time and U ("no void within W s wall after Play" if none); quits (exit code 0).
// The slider starts moving 2 s after Play, so a later first void is under the moved U.
void schedule_measurement(MainWindow& w, double seconds, bool solver_paused = false);
// Plays, moves the U slider, checks the running solver took the new U and that the window
// picture is not blank; prints the result and quits with 0 (pass) or 1 (fail).
void schedule_self_test(MainWindow& w, const QString& screenshot);
// Once the window is shown: exports the replay / comparison as a movie, prints
// "movie: N frames -> FILE" and quits (exit 0; 1 with the encoder's error).
void schedule_movie_export_and_quit(MainWindow& w, const QString& file);

}  // namespace bedlab::gui
