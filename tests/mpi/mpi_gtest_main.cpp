// gtest main for the tests that run as ranks under mpiexec: MPI around the tests, rank 0 prints,
// the other ranks report only through their exit status.
#include <gtest/gtest.h>

#include "parallel/comm.h"

int main(int argc, char** argv) {
  bedlab::parallel::init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!bedlab::parallel::is_root()) delete ::testing::UnitTest::GetInstance()->listeners().Release(
      ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  const int rc = RUN_ALL_TESTS();
  bedlab::parallel::finalize();
  return rc;
}
