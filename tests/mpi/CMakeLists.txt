# Decomposed runs under mpiexec (label "mpi"): the decomposed LBM against one rank, the CLI on 2 ranks.
if(NOT BEDLAB_MPI)
  return()
endif()
find_program(BEDLAB_MPIEXEC NAMES mpiexec mpirun)
if(NOT BEDLAB_MPIEXEC)
  message(WARNING "BEDLAB_MPI is on but no mpiexec was found: the mpi tests are not built (apt-get install openmpi-bin)")
  return()
endif()
add_executable(test_mpi_lbm test_mpi_lbm.cpp mpi_gtest_main.cpp)
target_link_libraries(test_mpi_lbm PRIVATE bedlab_core GTest::gtest)
# Open MPI refuses to run as root without these; --oversubscribe lets 2 (or 4) ranks share 2 cores;
# shared memory without the single-copy (CMA) path, which containers without ptrace refuse.
set(BEDLAB_MPI_RUN ${BEDLAB_MPIEXEC} --oversubscribe --allow-run-as-root -x OMP_NUM_THREADS=1)
foreach(np 2 4)
  add_test(NAME mpi.lbm_np${np} COMMAND ${BEDLAB_MPI_RUN} -n ${np} $<TARGET_FILE:test_mpi_lbm>)
  set_tests_properties(mpi.lbm_np${np} PROPERTIES LABELS "mpi" ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none" TIMEOUT 900)
endforeach()
# The DEM in slabs against the replicated DEM on 2 ranks.
add_executable(test_mpi_dem test_mpi_dem.cpp mpi_gtest_main.cpp)
target_link_libraries(test_mpi_dem PRIVATE bedlab_core GTest::gtest)
add_test(NAME mpi.dem_np2 COMMAND ${BEDLAB_MPI_RUN} -n 2 $<TARGET_FILE:test_mpi_dem>)
set_tests_properties(mpi.dem_np2 PROPERTIES LABELS "mpi" ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none" TIMEOUT 900)
# bedlab-cli under mpiexec (each test starts mpiexec itself): the LBM-DEM run, the DEM in slabs.
function(bedlab_mpi_cli_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE bedlab_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BEDLAB_CLI="$<TARGET_FILE:bedlab-cli>" BEDLAB_MPIEXEC="${BEDLAB_MPIEXEC}")
  add_dependencies(${name} bedlab-cli)
endfunction()
bedlab_mpi_cli_test(test_mpi_cli test_mpi_cli.cpp)
bedlab_mpi_cli_test(test_mpi_dem_cli test_mpi_dem_cli.cpp)
foreach(t cli dem_cli)
  add_test(NAME mpi.${t} COMMAND test_mpi_${t})
  set_tests_properties(mpi.${t} PROPERTIES LABELS "mpi" TIMEOUT 900 ENVIRONMENT "OMPI_MCA_btl_vader_single_copy_mechanism=none")
endforeach()
# Every shipped gas scene runs on 2 ranks (a few steps each).
add_test(NAME mpi.shipped_scenes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_scenes.sh $<TARGET_FILE:bedlab-cli>
                                         ${BEDLAB_MPIEXEC} ${PROJECT_SOURCE_DIR}/resources/scenes)
# (alone: the wide scene's 63 M-node lattice takes 12 GB on the two ranks)
set_tests_properties(mpi.shipped_scenes PROPERTIES LABELS "mpi" TIMEOUT 900 RUN_SERIAL TRUE
                     ENVIRONMENT "OMPI_MCA_btl_vader_single_copy_mechanism=none")
