add_executable(test_scene test_bad_scenes.cpp test_inlet_schedule.cpp test_shipped_scenes.cpp)
target_link_libraries(test_scene PRIVATE bedlab_scene GTest::gtest_main)
gtest_discover_tests(test_scene PROPERTIES LABELS "scene")
