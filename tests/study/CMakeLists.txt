# `bedlab-cli study accuracy --quick` through the real binary, the quality presets, and the
# built-effect list of every shipped scene as `scene explain` prints it.
add_executable(test_study test_study_cli.cpp test_presets.cpp test_scene_effects.cpp test_shipped_recordings.cpp
                          test_study_timestep.cpp)
target_link_libraries(test_study PRIVATE bedlab_core GTest::gtest_main)
target_include_directories(test_study PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
target_compile_definitions(test_study PRIVATE BEDLAB_CLI="$<TARGET_FILE:bedlab-cli>"
                           BEDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
if(TARGET bedlab_headless)
  target_compile_definitions(test_study PRIVATE BEDLAB_HAVE_HEADLESS=1)
endif()
add_dependencies(test_study bedlab-cli)
gtest_discover_tests(test_study PROPERTIES LABELS "study" TIMEOUT 900)

# The GUI's quality presets and cost readout, driven under Xvfb (views builds only).
find_program(XVFB_RUN xvfb-run)
if(TARGET bedlab_qt AND XVFB_RUN)
  find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
  add_executable(test_gui_presets test_gui_presets.cpp)
  target_link_libraries(test_gui_presets PRIVATE bedlab_qt Qt6::Test GTest::gtest)
  target_compile_definitions(test_gui_presets PRIVATE BEDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
  add_test(NAME study.gui_presets_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_gui_presets>)
  set_tests_properties(study.gui_presets_under_xvfb PROPERTIES LABELS "study;gui" TIMEOUT 300)
endif()

# The study charts rendered headless (views builds): size as set, not blank, data not hidden.
if(TARGET bedlab_headless)
  add_executable(test_study_charts test_study_charts.cpp ${PROJECT_SOURCE_DIR}/app/cli/study_chart.cpp
                                   ${PROJECT_SOURCE_DIR}/app/cli/study_plot.cpp)
  target_link_libraries(test_study_charts PRIVATE bedlab_headless bedlab_core GTest::gtest_main)
  target_include_directories(test_study_charts PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
  target_compile_definitions(test_study_charts PRIVATE BEDLAB_HAVE_HEADLESS=1)
  gtest_discover_tests(test_study_charts PROPERTIES LABELS "study" ENVIRONMENT "DISPLAY=")
endif()
