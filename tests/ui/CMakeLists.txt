# View tests: pure helpers, headless OSMesa rendering (DISPLAY unset) with a visual regression
# against tests/ui/reference/, and the GUI driven for real under Xvfb.
add_executable(test_views test_views.cpp)
target_link_libraries(test_views PRIVATE bedlab_views GTest::gtest_main)
gtest_discover_tests(test_views PROPERTIES LABELS "ui")

add_executable(test_headless test_headless.cpp)
target_link_libraries(test_headless PRIVATE bedlab_headless GTest::gtest)
target_compile_definitions(test_headless PRIVATE BEDLAB_UI_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
gtest_discover_tests(test_headless PROPERTIES LABELS "ui" ENVIRONMENT "DISPLAY=")

# Movies: bedlab-cli movie on a synthetic run, decoded back with ffprobe/ffmpeg.
find_program(FFMPEG ffmpeg)
if(TARGET bedlab-cli AND FFMPEG)
  add_executable(test_movie test_movie.cpp)
  target_link_libraries(test_movie PRIVATE bedlab_views bedlab_io GTest::gtest_main)
  target_compile_definitions(test_movie PRIVATE BEDLAB_CLI="$<TARGET_FILE:bedlab-cli>")
  add_test(NAME movie.cli_decodes COMMAND test_movie --gtest_filter=Movie.Cli*)
  set_tests_properties(movie.cli_decodes PROPERTIES LABELS "ui;movie" TIMEOUT 300)
endif()

if(TARGET bedlab-cli)
  add_test(NAME cli.version COMMAND $<TARGET_FILE:bedlab-cli> --version)
  set_tests_properties(cli.version PROPERTIES LABELS "ui" PASS_REGULAR_EXPRESSION "bedlab-cli ${PROJECT_VERSION}")
endif()

# Dev tool: synthetic-frame PNGs of every layout (screenshots/ and eyeballing).
add_executable(ui_render_probe render_probe.cpp)
target_link_libraries(ui_render_probe PRIVATE bedlab_headless)

# The GUI under Xvfb: in-process Qt Test driving of the real main window (test_gui), and the
# bedlab executable's own --self-test / --screenshot modes.
find_program(XVFB_RUN xvfb-run)
if(TARGET bedlab_qt AND XVFB_RUN)
  find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
  add_executable(test_gui test_gui.cpp)
  target_link_libraries(test_gui PRIVATE bedlab_qt Qt6::Test GTest::gtest)
  target_compile_definitions(test_gui PRIVATE
    BEDLAB_UI_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../resources/scenes")
  set(xvfb ${XVFB_RUN} -a -s "-screen 0 1280x1024x24")
  add_test(NAME gui.driven_under_xvfb COMMAND ${xvfb} $<TARGET_FILE:test_gui>)
  # --help / --version print without any display (no Qt platform plugin is loaded).
  if(TARGET bedlab)
    add_test(NAME gui.help_without_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
             $<TARGET_FILE:bedlab> --help)
    set_tests_properties(gui.help_without_display PROPERTIES LABELS "ui" PASS_REGULAR_EXPRESSION "--compare")
    add_test(NAME gui.version_without_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
             $<TARGET_FILE:bedlab> --version)
    set_tests_properties(gui.version_without_display PROPERTIES LABELS "ui" PASS_REGULAR_EXPRESSION "bedlab ${PROJECT_VERSION}")
  endif()
  set_tests_properties(gui.driven_under_xvfb PROPERTIES LABELS "ui;gui" TIMEOUT 300)
  if(TARGET bedlab)
    add_test(NAME gui.self_test COMMAND ${xvfb} $<TARGET_FILE:bedlab> --scene demo-settle
             --particles 400 --self-test --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_self_test.png)
    set_tests_properties(gui.self_test PROPERTIES LABELS "ui;gui" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "self-test: .*PASS")
    add_test(NAME gui.screenshot_and_quit COMMAND ${xvfb} $<TARGET_FILE:bedlab> --scene demo-settle
             --particles 300 --play --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_screenshot.png --quit-after 3)
    set_tests_properties(gui.screenshot_and_quit PROPERTIES LABELS "ui;gui" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "screenshot: ")
    # Replay: a real run written by bedlab-cli (fixture), opened in the GUI, snapshot shown and captured.
    add_test(NAME gui.replay_fixture_run COMMAND $<TARGET_FILE:bedlab-cli> run
             ${CMAKE_CURRENT_SOURCE_DIR}/../../resources/scenes/demo-settle.json --set run.duration_s=0.004
             --set output.snapshot_every_s=0.001 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/replay_run)
    set_tests_properties(gui.replay_fixture_run PROPERTIES FIXTURES_SETUP replay_run LABELS "ui;gui")
    add_test(NAME gui.replay_saved_run COMMAND ${xvfb} $<TARGET_FILE:bedlab>
             --open ${CMAKE_CURRENT_BINARY_DIR}/replay_run/snapshots.h5
             --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_replay.png --quit-after 3)
    set_tests_properties(gui.replay_saved_run PROPERTIES FIXTURES_REQUIRED replay_run LABELS "ui;gui" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "screenshot: ")
    if(FFMPEG)  # the movie export needs the ffmpeg program (scripts/setup.sh)
      # The replay's movie export (the GUI's own rendering), decoded back like the CLI's movie.
      add_test(NAME gui.replay_movie_export COMMAND ${xvfb} $<TARGET_FILE:bedlab>
               --open ${CMAKE_CURRENT_BINARY_DIR}/replay_run --export-movie ${CMAKE_CURRENT_BINARY_DIR}/gui_replay.mp4)
      set_tests_properties(gui.replay_movie_export PROPERTIES FIXTURES_REQUIRED replay_run FIXTURES_SETUP gui_movie
                           LABELS "ui;gui;movie" TIMEOUT 300 PASS_REGULAR_EXPRESSION "movie: 5 frames")
      if(TARGET test_movie)
        add_test(NAME gui.replay_movie_decodes COMMAND test_movie --gtest_filter=Movie.MovieNamedInTheEnvironment*)
        set_tests_properties(gui.replay_movie_decodes PROPERTIES FIXTURES_REQUIRED gui_movie LABELS "ui;gui;movie"
                             ENVIRONMENT "BEDLAB_CHECK_MOVIE=${CMAKE_CURRENT_BINARY_DIR}/gui_replay.mp4:5")
      endif()
    endif()
    # Two runs side by side: the GUI's --compare on two short runs, one clock, two beds.
    add_test(NAME gui.compare_two_runs COMMAND ${xvfb} $<TARGET_FILE:bedlab> --compare
             ${CMAKE_CURRENT_BINARY_DIR}/replay_run ${CMAKE_CURRENT_BINARY_DIR}/replay_run/snapshots.h5
             --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_compare.png --quit-after 3)
    set_tests_properties(gui.compare_two_runs PROPERTIES FIXTURES_REQUIRED replay_run LABELS "ui;gui" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "screenshot: ")
    # Two scenes live side by side: the shipped free-slip / no-slip pair, playing, captured.
    add_test(NAME gui.compare_live_pair COMMAND ${xvfb} $<TARGET_FILE:bedlab> --compare-live teach-bubbles
             teach-bubbles-no-slip --particles 300 --play --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_compare_live.png
             --quit-after 4)
    set_tests_properties(gui.compare_live_pair PROPERTIES LABELS "ui;gui" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "screenshot: .*left: t = .*right: t = ")
    # --measure-fps on the teaching preset: the one line ends with the wall time from Play to the
    # first void (core/metrics/first_void.h) and that frame's simulated time and U, or, when the
    # rule has not fired (a slow machine), the "no void" text; either form parses.
    add_test(NAME gui.measure_first_void COMMAND ${xvfb} $<TARGET_FILE:bedlab> --scene teach-bubbles --measure-fps 3)
    set_tests_properties(gui.measure_first_void PROPERTIES LABELS "ui;gui" TIMEOUT 300
                         PASS_REGULAR_EXPRESSION
                         "measure \\(solver running\\): [^\n]* sim s per wall s; (first void [0-9]+\\.[0-9][0-9] s wall after Play \\(t = [0-9]+\\.[0-9][0-9][0-9][0-9] s simulated, U = [0-9]+\\.[0-9][0-9][0-9] m/s\\)|no void within [0-9]+\\.[0-9] s wall after Play)\n")
    # A scene that does not exist: exit 2, the message names the argument and the file.
    add_test(NAME gui.compare_live_missing_scene COMMAND ${xvfb} $<TARGET_FILE:bedlab> --compare-live
             no-such-scene teach-bubbles)
    set_tests_properties(gui.compare_live_missing_scene PROPERTIES LABELS "ui;gui" TIMEOUT 120
                         PASS_REGULAR_EXPRESSION "--compare-live SCENE_A: no scene file \"no-such-scene\"")
  endif()
endif()
