//! \brief GoogleTest main that initialises Kokkos once for all tests of an executable.
#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // Test discovery (--gtest_list_tests) reads stdout, where Kokkos may print warnings.
    if (::testing::GTEST_FLAG(list_tests))
        return RUN_ALL_TESTS();
    Kokkos::ScopeGuard kokkos(argc, argv);
    return RUN_ALL_TESTS();
}
