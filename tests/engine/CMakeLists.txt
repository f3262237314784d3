add_executable(test_engine test_simulation.cpp test_run_recorder.cpp test_cli.cpp test_resume.cpp test_cli_resume.cpp
                           test_held_force_coupler.cpp)
target_link_libraries(test_engine PRIVATE bedlab_core GTest::gtest_main)
target_compile_definitions(test_engine PRIVATE BEDLAB_CLI="$<TARGET_FILE:bedlab-cli>")
add_dependencies(test_engine bedlab-cli)
gtest_discover_tests(test_engine PROPERTIES LABELS "engine" TIMEOUT 600)
