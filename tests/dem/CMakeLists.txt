# DEM tests (label "dem"). test_dem: fast unit/physics checks; test_dem_settle: the two
# 6144-particle Table 1 settles (minutes, see its header).
add_executable(test_dem
  test_contact_law.cpp test_collisions.cpp test_energy.cpp test_sizes_packing.cpp test_neighbors.cpp
  test_fused_batch.cpp test_slab_layout.cpp test_spin_barrier.cpp)
target_link_libraries(test_dem PRIVATE bedlab_engine GTest::gtest_main)
gtest_discover_tests(test_dem PROPERTIES LABELS "dem")

add_executable(test_dem_settle test_settle.cpp)
target_link_libraries(test_dem_settle PRIVATE bedlab_engine GTest::gtest_main)
gtest_discover_tests(test_dem_settle PROPERTIES LABELS "dem" TIMEOUT 900)
