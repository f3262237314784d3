# Effect-cost benchmark: ms per step of one bed with each effect on / off (see README.md).
add_executable(bedlab-bench-effects bench_effects.cpp)
target_link_libraries(bedlab-bench-effects PRIVATE bedlab_core)
target_compile_options(bedlab-bench-effects PRIVATE -Wall -Wextra)
