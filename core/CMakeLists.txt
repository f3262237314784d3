# bedlab_core: scene, DEM, gas models, engine, I/O. No Qt, no VTK.
file(GLOB_RECURSE BEDLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bedlab_core STATIC ${BEDLAB_CORE_SOURCES})
target_include_directories(bedlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bedlab_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(bedlab_core PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES})
target_compile_definitions(bedlab_core PUBLIC BEDLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bedlab_core PRIVATE -Wall -Wextra)
