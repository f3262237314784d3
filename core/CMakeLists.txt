# The core: scene, models, engine, I/O. No Qt, no VTK.
# One static library per folder (so a broken file in one area does not stop another area's
# build); bedlab_core links them all. A new .cpp in a folder needs no edit here.
#
# The order of the bedlab_module() lines is the floor plan, bottom first. A module depends
# only on modules above its line, and its files include only the folders its DEPS reach;
# module_graph.cmake fails the configure (and the build) on an upward include or a loop.
include(${CMAKE_CURRENT_SOURCE_DIR}/module_graph.cmake)

add_library(bedlab_base INTERFACE)
target_include_directories(bedlab_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedlab_base INTERFACE nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_compile_definitions(bedlab_base INTERFACE BEDLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BEDLAB_VERSION="${PROJECT_VERSION}")

add_library(bedlab_hdf5 INTERFACE)            # the serial HDF5 (not the MPI one libvtk9-dev pulls in)
target_include_directories(bedlab_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(bedlab_hdf5 INTERFACE ${HDF5_C_LIBRARIES})

bedlab_module(common)                         # Vec3, errors, shared correlations (headers)
bedlab_module(parallel DEPS common LIBS ${BEDLAB_MPI_LIBS})  # the ranks of a run: MPI or one process
if(BEDLAB_MPI)
  target_compile_definitions(bedlab_parallel PRIVATE BEDLAB_HAVE_MPI=1)
endif()
bedlab_module(scene DEPS common)              # scene file, validation, inlet schedule
bedlab_module(model DEPS common)              # the contract floor: Particles, Effect, World, Frame, registry
bedlab_module(dem DEPS scene model)           # soft-sphere DEM and its effects
# sqrt in the contact kernels inlines to one instruction without errno (the DEM never reads errno);
# trajectories are bitwise the same.
target_compile_options(bedlab_dem PRIVATE -fno-math-errno)
bedlab_module(dem_mpi DEPS dem parallel)     # the DEM decomposed into slabs over MPI ranks
bedlab_module(cfd DEPS scene model LIBS Eigen3::Eigen)  # CFD-DEM gas model
bedlab_module(lbm DEPS scene model parallel)           # LBM-DEM gas model
bedlab_module(io DEPS scene model LIBS bedlab_hdf5)     # HDF5 / XDMF / summary writers and readers
bedlab_module(metrics DEPS scene model)       # particle diagnostics: bed height, bubbles, convection
bedlab_module(engine DEPS dem dem_mpi cfd lbm io metrics)  # Simulation, the step loop, the list of modules' effects
bedlab_module(runner DEPS engine)             # solver thread, frame handoff, command queue
bedlab_module_graph_rules()

add_library(bedlab_core INTERFACE)
target_link_libraries(bedlab_core INTERFACE bedlab_engine bedlab_runner)
