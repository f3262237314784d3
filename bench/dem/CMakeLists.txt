# DEM benchmark: library (wired into `bedlab-cli bench dem`) and a standalone executable.
add_library(bedlab_bench_dem STATIC dem_benchmark.cpp)
target_include_directories(bedlab_bench_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedlab_bench_dem PUBLIC bedlab_engine)
target_compile_options(bedlab_bench_dem PRIVATE -Wall -Wextra)

add_executable(bedlab-bench-dem bedlab_bench_dem.cpp)
target_link_libraries(bedlab-bench-dem PRIVATE bedlab_bench_dem)
