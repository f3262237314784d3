# View tests: pure helpers, headless OSMesa rendering (DISPLAY unset) with a visual regression
# against tests/ui/reference/, and the GUI driven for real under Xvfb.
add_executable(test_views test_views.cpp)
target_link_libraries(test_views PRIVATE bedlab_views GTest::gtest_main)
gtest_discover_tests(test_views PROPERTIES LABELS "ui")

add_executable(test_headless test_headless.cpp)
target_link_libraries(test_headless PRIVATE bedlab_headless GTest::gtest)
target_compile_definitions(test_headless PRIVATE BEDLAB_UI_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
gtest_discover_tests(test_headless PROPERTIES LABELS "ui" ENVIRONMENT "DISPLAY=")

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
  endif()
endif()
