add_executable(test_engine test_simulation.cpp test_run_recorder.cpp test_cli.cpp test_resume.cpp test_cli_resume.cpp
                           test_held_force_coupler.cpp)
target_link_libraries(test_engine PRIVATE bedlab_core GTest::gtest_main)
target_compile_definitions(test_engine PRIVATE BEDLAB_CLI="$<TARGET_FILE:bedlab-cli>")
add_dependencies(test_engine bedlab-cli)
gtest_discover_tests(test_engine PROPERTIES LABELS "engine" TIMEOUT 600)

# The first-void rule on a real bedlab-cli run of the teaching preset (summary.json against the
# run's own timeseries.csv).
add_executable(test_first_void_run test_first_void_run.cpp)
target_link_libraries(test_first_void_run PRIVATE bedlab_core GTest::gtest_main)
target_compile_definitions(test_first_void_run PRIVATE BEDLAB_CLI="$<TARGET_FILE:bedlab-cli>")
add_dependencies(test_first_void_run bedlab-cli)
gtest_discover_tests(test_first_void_run PROPERTIES LABELS "engine" TIMEOUT 1800)

# The progress line's speed and ETA (app/cli/progress.cpp), fresh and resumed runs.
add_executable(test_progress test_progress.cpp ${PROJECT_SOURCE_DIR}/app/cli/progress.cpp)
target_include_directories(test_progress PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
target_link_libraries(test_progress PRIVATE GTest::gtest_main)
gtest_discover_tests(test_progress PROPERTIES LABELS "engine")
