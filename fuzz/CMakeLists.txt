# libFuzzer targets (configure with -DBEDLAB_FUZZ=ON and clang; see scripts/fuzz.sh).
# The scene sources are compiled into the target itself so that they carry the fuzzer's
# coverage instrumentation and ASan/UBSan whatever the rest of the build uses.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BEDLAB_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
endif()

set(BEDLAB_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
file(GLOB scene_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/scene/*.cpp)
add_executable(fuzz_scene fuzz_scene.cpp ${scene_srcs}
               ${PROJECT_SOURCE_DIR}/core/dem/damping.cpp
               ${PROJECT_SOURCE_DIR}/core/dem/time_step.cpp
               ${PROJECT_SOURCE_DIR}/core/cfd/cfd_params.cpp
               ${PROJECT_SOURCE_DIR}/core/lbm/lbm_params.cpp)
target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(fuzz_scene PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(fuzz_scene PRIVATE ${BEDLAB_FUZZ_FLAGS})
target_link_options(fuzz_scene PRIVATE ${BEDLAB_FUZZ_FLAGS})
