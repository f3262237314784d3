# LBM kernel benchmark: library (wired into `bedlab-cli bench lbm`) and the standalone `bench_lbm`.
add_library(bedlab_bench_lbm STATIC lbm_benchmark.cpp triad.cpp)
target_include_directories(bedlab_bench_lbm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedlab_bench_lbm PUBLIC bedlab_lbm)

add_executable(bench_lbm lbm_bench.cpp)
target_link_libraries(bench_lbm PRIVATE bedlab_bench_lbm)
