add_executable(test_cfd test_drag_laws.cpp test_void_fraction.cpp test_box_void_fraction.cpp test_cfd_params.cpp test_empty_column.cpp
               test_packed_bed.cpp
               test_hovering.cpp)
target_link_libraries(test_cfd PRIVATE bedlab_cfd GTest::gtest_main)
gtest_discover_tests(test_cfd PROPERTIES LABELS "cfd")

# The CFD-DEM coupling with the real DEM effects and the engine: fluidised plateau, reduced
# sweep, checkpoint/resume of the gas, and the particle-based bubble metric.
add_executable(test_cfd_dem test_fluidised.cpp test_sweep.cpp test_bubble_metric.cpp test_cfd_resume.cpp
               test_keeps_moving.cpp)
target_link_libraries(test_cfd_dem PRIVATE bedlab_engine GTest::gtest_main)
gtest_discover_tests(test_cfd_dem PROPERTIES LABELS "cfd" TIMEOUT 900)
