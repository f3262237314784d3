# bedlab-bench-mpi: the decomposed LBM gas of the Table 1 box on the ranks of mpiexec (README.md).
if(BEDLAB_MPI)
  add_executable(bedlab-bench-mpi mpi_bench.cpp)
  target_link_libraries(bedlab-bench-mpi PRIVATE bedlab_core)
endif()
# bedlab-bench-dem-mpi: the Table 1 DEM replicated or in slabs on the ranks of mpiexec (README.md).
if(BEDLAB_MPI)
  add_executable(bedlab-bench-dem-mpi dem_mpi_bench.cpp)
  target_link_libraries(bedlab-bench-dem-mpi PRIVATE bedlab_bench_dem bedlab_core)
endif()
