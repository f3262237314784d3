# bedlab-bench-mpi: the decomposed LBM gas of the Table 1 box on the ranks of mpiexec (README.md).
if(BEDLAB_MPI)
  add_executable(bedlab-bench-mpi mpi_bench.cpp)
  target_link_libraries(bedlab-bench-mpi PRIVATE bedlab_core)
endif()
