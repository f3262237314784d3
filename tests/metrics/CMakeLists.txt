# Particle-metric rules on constructed sample sequences (no simulation).
add_executable(test_metrics test_first_void.cpp)
target_link_libraries(test_metrics PRIVATE bedlab_metrics GTest::gtest_main)
gtest_discover_tests(test_metrics PROPERTIES LABELS "metrics")
