//! \brief GoogleTest main for tests run under mpirun: MPI, then Kokkos, then the tests. Every
//! rank runs every test (the tests are collective); a failure on any rank fails the run.
#include "comm/Communicator.hpp"

#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    if (::testing::GTEST_FLAG(list_tests))
        return RUN_ALL_TESTS();
    billow::Communicator::initialise(argc, argv);
    int code = 0;
    {
        Kokkos::ScopeGuard kokkos(argc, argv);
        code = RUN_ALL_TESTS();
        // The run fails if any rank failed.
        code = static_cast<int>(billow::Communicator::world().sum(code != 0 ? 1 : 0) > 0);
    }
    billow::Communicator::finalise();
    return code;
}
