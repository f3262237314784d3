# The core: scene, DEM, gas models, engine, I/O. No Qt, no VTK.
# One static library per folder (so a broken file in one area does not stop another area's
# build); bedlab_core links them all. A new .cpp in a folder needs no edit here.
function(bedlab_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(target bedlab_${name})
  if(srcs)
    add_library(${target} STATIC ${srcs})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    target_link_libraries(${target} PUBLIC bedlab_base ${M_DEPS})
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE bedlab_base ${M_DEPS})
  endif()
endfunction()

add_library(bedlab_base INTERFACE)
target_include_directories(bedlab_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedlab_base INTERFACE nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_compile_definitions(bedlab_base INTERFACE BEDLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BEDLAB_VERSION="${PROJECT_VERSION}")

bedlab_module(scene)                          # scene file, validation, inlet schedule (includes common/)
bedlab_module(dem DEPS bedlab_scene)          # soft-sphere DEM and its effects
add_library(bedlab_hdf5 INTERFACE)            # the serial HDF5 (not the MPI one libvtk9-dev pulls in)
target_include_directories(bedlab_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(bedlab_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
bedlab_module(io DEPS bedlab_scene bedlab_hdf5)  # HDF5 / XDMF / summary writers and readers
bedlab_module(cfd DEPS bedlab_scene Eigen3::Eigen)  # CFD-DEM gas model
bedlab_module(lbm DEPS bedlab_scene)          # LBM-DEM gas model
bedlab_module(engine DEPS bedlab_dem bedlab_cfd bedlab_lbm bedlab_io)  # effect registry + Simulation
bedlab_module(runner DEPS bedlab_engine)      # solver thread, frame handoff, command queue

add_library(bedlab_core INTERFACE)
target_link_libraries(bedlab_core INTERFACE bedlab_engine bedlab_runner)
