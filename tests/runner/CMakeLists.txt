# Runner tests: solver thread, frame handoff, command queue (FakeStepper), and a copy built with
# ThreadSanitizer in every build (label "tsan"). With -DBEDLAB_TSAN=ON the whole tree is
# instrumented and test_runner itself runs under TSan too.
add_executable(test_runner test_runner.cpp)
target_link_libraries(test_runner PRIVATE bedlab_runner GTest::gtest_main)
gtest_discover_tests(test_runner PROPERTIES LABELS "runner")

if(NOT BEDLAB_TSAN AND NOT BEDLAB_ASAN)
  file(GLOB runner_srcs ${CMAKE_CURRENT_SOURCE_DIR}/../../core/runner/*.cpp)
  list(FILTER runner_srcs EXCLUDE REGEX "simulation_stepper\\.cpp$")  # no engine: fake only
  add_executable(test_runner_tsan test_runner.cpp ${runner_srcs})
  target_include_directories(test_runner_tsan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../core)
  target_compile_options(test_runner_tsan PRIVATE -fsanitize=thread -g -O1)
  target_link_options(test_runner_tsan PRIVATE -fsanitize=thread)
  target_link_libraries(test_runner_tsan PRIVATE GTest::gtest_main)
  gtest_discover_tests(test_runner_tsan PROPERTIES LABELS "runner;tsan"
                       ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1 second_deadlock_stack=1")
endif()

# The same runner over the real engine (needs bedlab_engine built from its sources).
get_target_property(engine_type bedlab_engine TYPE)
if(engine_type STREQUAL "STATIC_LIBRARY")
  add_executable(test_runner_simulation test_runner_simulation.cpp)
  target_link_libraries(test_runner_simulation PRIVATE bedlab_runner bedlab_engine GTest::gtest_main)
  target_compile_definitions(test_runner_simulation PRIVATE
    BEDLAB_RUNNER_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../../resources/scenes")
  gtest_discover_tests(test_runner_simulation PROPERTIES LABELS "runner")
endif()
