add_executable(test_cfd test_drag_laws.cpp test_void_fraction.cpp test_cfd_params.cpp test_empty_column.cpp
               test_packed_bed.cpp
               test_hovering.cpp)
target_link_libraries(test_cfd PRIVATE bedlab_cfd GTest::gtest_main)
gtest_discover_tests(test_cfd PROPERTIES LABELS "cfd")

# The CFD-DEM coupling with the real DEM effects (fluidised plateau; disabled, see its header).
add_executable(test_cfd_dem test_fluidised.cpp)
target_link_libraries(test_cfd_dem PRIVATE bedlab_cfd bedlab_dem GTest::gtest_main)
gtest_discover_tests(test_cfd_dem PROPERTIES LABELS "cfd" TIMEOUT 900)
