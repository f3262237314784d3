# LBM kernel benchmark: MLUPS of the Table 1 bed box (fluid only or with the PSM coupling).
add_executable(bench_lbm lbm_bench.cpp)
target_link_libraries(bench_lbm PRIVATE bedlab_lbm)
target_include_directories(bench_lbm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/lbm)
