# LBM tests: lattice (Poiseuille, duct, Zou-He), PSM (solid fraction, drag, Galilean), units, effect, resume, packed bed.
add_executable(test_lbm test_lattice.cpp test_psm.cpp test_effect.cpp test_coupling.cpp test_resume.cpp test_packed_bed.cpp
                        test_solid_map_incremental.cpp test_solid_map_sampling.cpp test_pressure_split.cpp
                        test_outlet_height.cpp test_inlet_gap.cpp test_gas_speed_guard.cpp test_block_decomposition.cpp)
target_link_libraries(test_lbm PRIVATE bedlab_lbm bedlab_core GTest::gtest_main)
gtest_discover_tests(test_lbm PROPERTIES LABELS "lbm" DISCOVERY_TIMEOUT 60)
# PSM effective wall position (plane Poiseuille between partially saturated slabs, docs/models/psm-wall-position.md).
add_executable(test_lbm_wall test_psm_wall_position.cpp test_psm_wall_scans.cpp test_psm_wall_bed.cpp)
target_link_libraries(test_lbm_wall PRIVATE bedlab_lbm bedlab_core GTest::gtest_main)
gtest_discover_tests(test_lbm_wall PROPERTIES LABELS "lbm" DISCOVERY_TIMEOUT 60)
# The PSM option set the convergence study picks converges to Zick & Homsy on simple-cubic arrays.
add_executable(test_psm_convergence test_psm_convergence.cpp ${PROJECT_SOURCE_DIR}/app/cli/study_psm.cpp)
target_link_libraries(test_psm_convergence PRIVATE bedlab_lbm bedlab_core GTest::gtest_main)
target_include_directories(test_psm_convergence PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
gtest_discover_tests(test_psm_convergence PROPERTIES LABELS "lbm" DISCOVERY_TIMEOUT 60)
# The AA streaming pattern tried in `bench lbm --aa` equals the solver's two-lattice sweep to round-off.
if(TARGET bedlab_bench_lbm)
  add_executable(test_aa_pattern test_aa_pattern.cpp)
  target_link_libraries(test_aa_pattern PRIVATE bedlab_bench_lbm bedlab_lbm GTest::gtest_main)
  gtest_discover_tests(test_aa_pattern PROPERTIES LABELS "lbm")
endif()
