# I/O tests (label "io"): HDF5 snapshots and their errors, XDMF sidecar, checkpoints
# (atomic replace, SIGKILL mid-write), CSV and summary JSON writers.
add_executable(test_io
  test_snapshots.cpp test_snapshot_errors.cpp test_xdmf.cpp test_checkpoint.cpp test_csv_summary.cpp
  test_recording.cpp)
target_link_libraries(test_io PRIVATE bedlab_io GTest::gtest_main)
gtest_discover_tests(test_io PROPERTIES LABELS "io"
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
