# billow's test suite: unit (kernels, neighbours, decks, I/O), physics, CLI, ecosystem (yt).
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests compile at -O2 in Release builds, a quarter less compile time: what they check does not
# depend on it (no flag of billow's reassociates floating point). PairLanes.cpp keeps -O3: it
# checks the pair loops' vectorised lanes against one pair at a time, as the schemes' units
# compile them.
add_library(billow_test_flags INTERFACE)
target_compile_options(billow_test_flags INTERFACE $<$<CONFIG:Release>:-O2>)
set_source_files_properties(unit/PairLanes.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O3>)

# The validation harness (runs decks in-process, errors against exact references), shared by
# the tests and the accuracy-cost report (perf/Pareto.cpp).
add_library(billow_validation_support STATIC support/SceneRun.cpp support/ShockTubeErrors.cpp
            support/SceneErrors.cpp)
target_compile_definitions(billow_validation_support PRIVATE
                           BILLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(billow_validation_support PUBLIC billow::app billow_warnings
                      PRIVATE billow_test_flags)
target_include_directories(billow_validation_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
billow_precompiled_headers(billow_validation_support)

add_library(billow_test_main STATIC support/KokkosMain.cpp)
target_link_libraries(billow_test_main PUBLIC billow_validation_support GTest::gtest billow_test_flags)
# The test executables' own precompiled header: billow_core's and GoogleTest's.
if(BILLOW_PRECOMPILED_HEADERS)
  target_precompile_headers(billow_test_main PRIVATE ${BILLOW_PRECOMPILED} <gtest/gtest.h>)
endif()
function(billow_test_precompiled_headers target)
  if(BILLOW_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM billow_test_main)
  endif()
endfunction()

# One executable per test directory keeps link time down; each TEST is its own ctest entry.
add_executable(billow_unit_tests
  unit/SmoothingKernels.cpp
  unit/CellSort.cpp
  unit/NeighborList.cpp
  unit/PairLanes.cpp
  unit/Halo.cpp
  unit/ParticleSet.cpp
  unit/Deck.cpp
  unit/Snapshot.cpp
  unit/Reduce.cpp
  unit/ExactRiemann.cpp
  unit/SedovSolution.cpp
  unit/SphTerms.cpp
  unit/MfmTerms.cpp
  unit/PhysicalViscosity.cpp
  unit/KhiDiagnostics.cpp
  unit/SchemeContract.cpp)
target_link_libraries(billow_unit_tests PRIVATE billow_test_main)
billow_test_precompiled_headers(billow_unit_tests)
gtest_discover_tests(billow_unit_tests PROPERTIES LABELS unit ENVIRONMENT OMP_PROC_BIND=false
                     DISCOVERY_TIMEOUT 60)

add_executable(billow_physics_tests physics/FreeStreaming.cpp physics/BadState.cpp
               physics/MfmGradients.cpp physics/ViscousTerms.cpp physics/PassReads.cpp)
target_link_libraries(billow_physics_tests PRIVATE billow_test_main)
billow_test_precompiled_headers(billow_physics_tests)
gtest_discover_tests(billow_physics_tests PROPERTIES LABELS physics ENVIRONMENT OMP_PROC_BIND=false
                     DISCOVERY_TIMEOUT 60)

# Full runs against exact solutions (seconds to a minute each): release builds only.
add_executable(billow_validation_tests physics/SodShockTube.cpp physics/SedovBlast.cpp
               physics/GreshoVortex.cpp physics/PairingInstability.cpp
               physics/MfmShockTubes.cpp physics/ViscousFlows.cpp physics/KhiGrowth.cpp)
target_link_libraries(billow_validation_tests PRIVATE billow_test_main)
billow_test_precompiled_headers(billow_validation_tests)
# One at a time: each uses every core, and OpenMP teams sharing cores spin-wait each other
# into slowdowns of 10x and more.
gtest_discover_tests(billow_validation_tests PROPERTIES LABELS validation RUN_SERIAL TRUE
                     ENVIRONMENT OMP_PROC_BIND=false DISCOVERY_TIMEOUT 60)

# The scheme contract's check names what a scheme lacks: a scheme without force() must fail to
# compile with that message (tests/contract/MissingForce.cpp, built only by this test).
add_library(billow_contract_probe OBJECT EXCLUDE_FROM_ALL contract/MissingForce.cpp)
target_link_libraries(billow_contract_probe PRIVATE billow::hydro)
add_test(NAME contract.missing_member
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target billow_contract_probe)
set_tests_properties(contract.missing_member PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "a scheme provides force\\(driver, rows")

add_test(NAME cli.errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors.sh $<TARGET_FILE:billow>)
add_test(NAME cli.run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run.sh $<TARGET_FILE:billow>)
set_tests_properties(cli.errors cli.run PROPERTIES LABELS cli)

add_test(NAME ecosystem.yt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ecosystem/yt.sh $<TARGET_FILE:billow>)
set_tests_properties(ecosystem.yt PROPERTIES LABELS ecosystem)

# Documentation helper: the kernel table plotted by docs/plots/kernels.py.
add_executable(billow_kernel_table support/KernelTable.cpp)
target_link_libraries(billow_kernel_table PRIVATE billow::kernels billow_warnings)
add_executable(billow_exact_profiles support/ExactProfiles.cpp)
target_link_libraries(billow_exact_profiles PRIVATE billow::analysis billow_warnings)

# MPI: the same tests on 1-4 ranks (oversubscribed on small machines), one OpenMP thread each.
find_program(BILLOW_MPIEXEC NAMES mpirun mpiexec)
if(BILLOW_MPIEXEC)
  set(BILLOW_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
      OMP_PROC_BIND=false)
  add_executable(billow_mpi_tests mpi/MpiMain.cpp mpi/HaloNeighbours.cpp mpi/ParallelFiles.cpp)
  target_link_libraries(billow_mpi_tests PRIVATE billow_validation_support GTest::gtest
                        billow_test_flags)
  billow_test_precompiled_headers(billow_mpi_tests)
  set(BILLOW_MPI_FILES_DIR ${CMAKE_CURRENT_BINARY_DIR}/mpi_files)
  file(MAKE_DIRECTORY ${BILLOW_MPI_FILES_DIR})
  set(BILLOW_MPI_GTESTS)
  foreach(ranks 1 2 3 4)
    add_test(NAME mpi.halo.${ranks}
             COMMAND ${BILLOW_MPIEXEC} -n ${ranks} --oversubscribe --bind-to none
                     $<TARGET_FILE:billow_mpi_tests> --gtest_filter=-ParallelFiles.*)
    add_test(NAME mpi.files.${ranks}
             COMMAND ${BILLOW_MPIEXEC} -n ${ranks} --oversubscribe --bind-to none
                     $<TARGET_FILE:billow_mpi_tests> --gtest_filter=ParallelFiles.*
             WORKING_DIRECTORY ${BILLOW_MPI_FILES_DIR})
    list(APPEND BILLOW_MPI_GTESTS mpi.halo.${ranks} mpi.files.${ranks})
  endforeach()
  add_test(NAME mpi.ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/ranks.sh $<TARGET_FILE:billow>
                   ${BILLOW_MPIEXEC})
  add_test(NAME mpi.restart
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/restart.sh $<TARGET_FILE:billow>
                   ${BILLOW_MPIEXEC})
  set_tests_properties(${BILLOW_MPI_GTESTS} mpi.ranks mpi.restart
                       PROPERTIES
                       LABELS mpi ENVIRONMENT "${BILLOW_MPI_ENV}" RUN_SERIAL TRUE
                       TIMEOUT 600) # a rank failing alone can leave the others waiting
endif()
