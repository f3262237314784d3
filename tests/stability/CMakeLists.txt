# Hard cases that must stay numerically stable: DEM, CFD-DEM and LBM-DEM through the
# public Simulation. One OpenMP thread: the cases are tiny and the machines are shared.
add_executable(test_stability test_dem_hard_cases.cpp test_cfd_hard_cases.cpp test_lbm_hard_cases.cpp)
target_link_libraries(test_stability PRIVATE bedlab_core GTest::gtest_main)
gtest_discover_tests(test_stability PROPERTIES LABELS "stability" TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
