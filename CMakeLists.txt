# billow: portable particle hydrodynamics (SPH and MFM) on Kokkos.
cmake_minimum_required(VERSION 3.18)
project(billow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BILLOW_ENABLE_TESTS "Build the test suite" ON)
option(BILLOW_ENABLE_BENCHMARKS "Build the benchmarks in perf/" ON)
option(BILLOW_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BILLOW_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(BILLOW_NATIVE "Compile for this machine's CPU (-march=native): the pair loops' lanes \
vectorise with its gathers; OFF for a binary that runs on any x86-64" ON)
option(BILLOW_PRECOMPILED_HEADERS "Parse Kokkos' headers once for all of billow's units (not \
under nvcc or hipcc, which take no precompiled headers)" ON)

find_package(Kokkos 3.4 REQUIRED)
find_package(MPI REQUIRED COMPONENTS C)
# Snapshots are written collectively through MPI-IO: parallel HDF5 (libhdf5-openmpi-dev).
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "billow writes snapshots with parallel HDF5, but the HDF5 found "
                      "(${HDF5_C_INCLUDE_DIRS}) is a serial build; install libhdf5-openmpi-dev")
endif()
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Flags for billow's own targets (never for Kokkos, whose headers are system includes).
add_library(billow_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT Kokkos_ENABLE_CUDA)
  target_compile_options(billow_warnings INTERFACE -Wall -Wextra -pedantic)
  if(BILLOW_WARNINGS_AS_ERRORS)
    target_compile_options(billow_warnings INTERFACE -Werror)
  endif()
  # sqrt's errno on a negative argument (which billow never reads) makes GCC guard every
  # square root with a compare and a library call: the pair loops' 1-2 per pair. Results are
  # the same bits.
  target_compile_options(billow_warnings INTERFACE $<$<CONFIG:Release>:-fno-math-errno>)
  # billow never enables floating-point traps. Assuming it might, GCC will not convert a float
  # field (FieldKind::Single) to double where the source has not already decided to use it,
  # and sinks the force pass' terms under the lane's "counts", which leaves its lanes
  # unvectorised. Results are the same bits.
  target_compile_options(billow_warnings INTERFACE $<$<CONFIG:Release>:-fno-trapping-math>)
  # No multiply-add fused that the source does not write: the same bits whatever the vector
  # width (SSE2, AVX2, AVX-512), with or without BILLOW_NATIVE, and in the pair loops' lane form
  # as one pair at a time (src/neighbors/NeighborLoop.hpp).
  target_compile_options(billow_warnings INTERFACE -ffp-contract=off)
  if(BILLOW_NATIVE AND NOT Kokkos_ENABLE_HIP)
    target_compile_options(billow_warnings INTERFACE -march=native)
  endif()
endif()
if(Kokkos_ENABLE_CUDA)
  # nvcc only warns when device code calls a host function, which then fails at run time on a
  # GPU: make those errors so the compile check catches them (20011: host from host-device,
  # 20014: host from device).
  target_compile_options(billow_warnings INTERFACE "SHELL:-Xcudafe --diag_error=20011"
                                                   "SHELL:-Xcudafe --diag_error=20014")
endif()
if(BILLOW_ENABLE_SANITIZERS)
  target_compile_options(billow_warnings INTERFACE -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(billow_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Kokkos' core header and the standard headers it pulls in are most of what every unit parses:
# they are parsed once, into billow_core's precompiled header, which every other target reuses
# (their flags are the same billow_warnings flags; the tests have one with GoogleTest too,
# tests/CMakeLists.txt). Eigen stays out: the units that include it are too few to pay for
# loading a larger header in every other.
set(BILLOW_PRECOMPILED <Kokkos_Core.hpp> <string> <vector>)
if(Kokkos_ENABLE_CUDA OR Kokkos_ENABLE_HIP)
  set(BILLOW_PRECOMPILED_HEADERS OFF)
endif()
function(billow_precompiled_headers target)
  if(BILLOW_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM billow_core)
  endif()
endfunction()

# billow::kernels: header-only, device-callable physics (what is computed).
add_library(billow_kernels INTERFACE)
add_library(billow::kernels ALIAS billow_kernels)
target_include_directories(billow_kernels INTERFACE ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(billow_kernels INTERFACE Kokkos::kokkos Eigen3::Eigen)

# One target per room of src/ (docs/architecture.md draws them), each linking only rooms below
# it. A room's headers are reachable through its target alone: its include root holds one
# link, rooms/<room>/<room> -> src/<room>, so "hydro/X.hpp" resolves only in rooms that link
# hydro, and an include across the layering fails the build.
# HOST: a room of host-side bookkeeping (files, decks, analysis, the command line) whose speed
# does not matter to a step; it compiles at -O2 in Release builds, a quarter less compile time.
function(billow_room name)
  cmake_parse_arguments(ROOM "HOST" "" "SOURCES;LINKS" ${ARGN})
  set(root ${PROJECT_BINARY_DIR}/rooms/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${name} ${root}/${name} SYMBOLIC)
  add_library(billow_${name} STATIC ${ROOM_SOURCES})
  add_library(billow::${name} ALIAS billow_${name})
  target_include_directories(billow_${name} PUBLIC ${root})
  target_link_libraries(billow_${name} PUBLIC ${ROOM_LINKS} PRIVATE billow_warnings)
  if(ROOM_HOST)
    target_compile_options(billow_${name} PRIVATE $<$<CONFIG:Release>:-O2>)
  endif()
  if(name STREQUAL "core")
    if(BILLOW_PRECOMPILED_HEADERS)
      target_precompile_headers(billow_core PRIVATE ${BILLOW_PRECOMPILED})
    endif()
  else()
    billow_precompiled_headers(billow_${name})
  endif()
endfunction()

# The smoothing kernels: the one list of kernels/smoothing/KernelList.hpp (AllKernelDefs) is
# the default of BILLOW_KERNELS, which may restrict what a build instantiates.
file(READ ${PROJECT_SOURCE_DIR}/kernels/smoothing/KernelList.hpp kernel_list_text)
string(REGEX MATCH "AllKernelDefs[ \n]*=[ \n]*KernelDefList<([^>]*)>" _ "${kernel_list_text}")
string(REGEX REPLACE "[ \n]" "" kernel_list "${CMAKE_MATCH_1}")
string(REPLACE "," ";" kernel_list "${kernel_list}")
if(NOT kernel_list)
  message(FATAL_ERROR "no AllKernelDefs list found in kernels/smoothing/KernelList.hpp")
endif()
set(BILLOW_KERNELS ${kernel_list} CACHE STRING "Kernel definitions to instantiate")
foreach(kernel IN LISTS BILLOW_KERNELS)
  if(NOT kernel IN_LIST kernel_list)
    message(FATAL_ERROR "BILLOW_KERNELS names ${kernel}, which is not in AllKernelDefs "
                        "(kernels/smoothing/KernelList.hpp): ${kernel_list}")
  endif()
endforeach()
set(BILLOW_DIMENSIONS 1 2 3 CACHE STRING "Dimensions to instantiate")

# One translation unit per (scheme variant, kernel, dimension): each instantiates that scheme
# alone (the time loop, outputs and analysis are compiled once), so they compile in parallel
# and a change to one scheme recompiles only its own units. The generated registry tells the
# factory what exists. Each variant: its header and its type, with @KERNEL@ standing for the
# kernel type, and optionally the only kernels and dimensions it is built for.
set(BILLOW_SCHEMES sph sph_conduction mfm mfm_exact sph_viscosity sph_conduction_viscosity
    mfm_viscosity)
set(BILLOW_SCHEME_sph_HEADER hydro/sph/SphScheme.hpp)
set(BILLOW_SCHEME_sph_TYPE "SphScheme<@KERNEL@, false>")
set(BILLOW_SCHEME_sph_conduction_HEADER hydro/sph/SphScheme.hpp)
set(BILLOW_SCHEME_sph_conduction_TYPE "SphScheme<@KERNEL@, true>")
set(BILLOW_SCHEME_mfm_HEADER hydro/mfm/MfmScheme.hpp)
set(BILLOW_SCHEME_mfm_TYPE "MfmScheme<@KERNEL@, kernels::riemann::HllcSolver>")
set(BILLOW_SCHEME_mfm_exact_HEADER hydro/mfm/MfmScheme.hpp)
set(BILLOW_SCHEME_mfm_exact_TYPE "MfmScheme<@KERNEL@, kernels::riemann::ExactSolver>")
# The exact solver is the reference, several times HLLC's cost: only the thesis' MFM kernels.
set(BILLOW_SCHEME_mfm_exact_KERNELS CubicSplineDef WendlandC6Def)
# Physical viscosity (thesis chapter 4): the thesis' kernels, in 2D and 3D (shear needs two).
set(BILLOW_SCHEME_sph_viscosity_HEADER hydro/sph/SphScheme.hpp)
set(BILLOW_SCHEME_sph_viscosity_TYPE "SphScheme<@KERNEL@, false, true>")
set(BILLOW_SCHEME_sph_conduction_viscosity_HEADER hydro/sph/SphScheme.hpp)
set(BILLOW_SCHEME_sph_conduction_viscosity_TYPE "SphScheme<@KERNEL@, true, true>")
set(BILLOW_SCHEME_mfm_viscosity_HEADER hydro/mfm/MfmScheme.hpp)
set(BILLOW_SCHEME_mfm_viscosity_TYPE "MfmScheme<@KERNEL@, kernels::riemann::HllcSolver, true>")
foreach(scheme sph_viscosity sph_conduction_viscosity mfm_viscosity)
  set(BILLOW_SCHEME_${scheme}_KERNELS CubicSplineDef WendlandC6Def)
  set(BILLOW_SCHEME_${scheme}_DIMENSIONS 2 3)
endforeach()
# A build may instantiate a subset of the variants (the CUDA compile check does).
set(BILLOW_SCHEME_SUBSET "" CACHE STRING "Scheme variants to instantiate (empty: all)")
if(BILLOW_SCHEME_SUBSET)
  set(BILLOW_SCHEMES ${BILLOW_SCHEME_SUBSET})
endif()
set(BILLOW_INSTANTIATIONS)
set(registry_includes "")
set(registry_entries "")
foreach(scheme IN LISTS BILLOW_SCHEMES)
  set(header ${BILLOW_SCHEME_${scheme}_HEADER})
  if(NOT registry_includes MATCHES "${header}")
    string(APPEND registry_includes "#include \"${header}\"\n")
  endif()
  foreach(kernel IN LISTS BILLOW_KERNELS)
    if(DEFINED BILLOW_SCHEME_${scheme}_KERNELS AND NOT kernel IN_LIST BILLOW_SCHEME_${scheme}_KERNELS)
      continue()
    endif()
    foreach(dim IN LISTS BILLOW_DIMENSIONS)
      if(DEFINED BILLOW_SCHEME_${scheme}_DIMENSIONS AND NOT dim IN_LIST BILLOW_SCHEME_${scheme}_DIMENSIONS)
        continue()
      endif()
      string(REPLACE "@KERNEL@" "kernels::SmoothingKernel<kernels::${kernel}, ${dim}>" type
             "${BILLOW_SCHEME_${scheme}_TYPE}")
      set(out ${PROJECT_BINARY_DIR}/generated/instantiations/${scheme}_${kernel}_${dim}d.cpp)
      file(CONFIGURE OUTPUT ${out} CONTENT
"//! \\brief Generated by CMakeLists.txt: the scheme ${type}.
#include \"${header}\"
#include \"hydro/SchemeAdapter.hpp\"
#include \"smoothing/KernelList.hpp\"

namespace billow {
template AnyScheme makeScheme<${type}>(const SchemeParams&);
} // namespace billow
")
      list(APPEND BILLOW_INSTANTIATIONS ${out})
      string(APPEND registry_entries
             "        {${type}::variant, kernels::${kernel}::name, ${dim}, &makeScheme<${type}>},\n")
    endforeach()
  endforeach()
endforeach()
set(registry ${PROJECT_BINARY_DIR}/generated/instantiations/Registry.cpp)
file(CONFIGURE OUTPUT ${registry} CONTENT
"//! \\brief Generated by CMakeLists.txt: the schemes this build instantiated.
#include \"hydro/SchemeRegistry.hpp\"
${registry_includes}#include \"smoothing/KernelList.hpp\"

namespace billow {
const std::vector<RegistryEntry>& compiledSchemes() {
    static const std::vector<RegistryEntry> entries{
${registry_entries}    };
    return entries;
}
} // namespace billow
")
list(APPEND BILLOW_INSTANTIATIONS ${registry})

billow_room(core SOURCES src/core/ParticleSet.cpp LINKS billow::kernels)
billow_room(neighbors SOURCES src/neighbors/NeighborList.cpp src/neighbors/VerletList.cpp
            LINKS billow::core)
billow_room(comm
  SOURCES src/comm/AgreeOnError.cpp src/comm/Communicator.cpp src/comm/Decomposition.cpp
          src/comm/Domains.cpp src/comm/GatherParticles.cpp src/comm/GhostExchange.cpp
          src/comm/Halo.cpp src/comm/Migrate.cpp
  LINKS billow::core MPI::MPI_C)
billow_room(io HOST
  SOURCES src/io/AtomicFile.cpp src/io/Deck.cpp src/io/Hdf5.cpp src/io/HostTransfer.cpp
          src/io/InitialConditions.cpp src/io/Progress.cpp src/io/Restart.cpp src/io/Snapshot.cpp
  LINKS billow::comm yaml-cpp ${HDF5_C_LIBRARIES})
target_include_directories(billow_io SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
# Under CMAKE_UNITY_BUILD (the CUDA check: nvcc pays seconds per unit before it compiles a
# line) the generated units stay units of their own, each a heavy one to compile in parallel.
set_source_files_properties(${BILLOW_INSTANTIATIONS} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
billow_room(hydro
  SOURCES src/hydro/BadParticle.cpp src/hydro/HydroDriver.cpp src/hydro/SchemeRegistry.cpp
          src/hydro/SharedSteps.cpp src/hydro/SmoothingLengthSolver.cpp
          src/hydro/mfm/MfmSteps.cpp src/hydro/sph/SphSteps.cpp ${BILLOW_INSTANTIATIONS}
  LINKS billow::neighbors billow::comm)
billow_room(integrate SOURCES src/integrate/KickDriftKick.cpp LINKS billow::hydro)
billow_room(analysis HOST
  SOURCES src/analysis/ErfFit.cpp src/analysis/KhiAnalysis.cpp src/analysis/KhiDiagnostics.cpp
          src/analysis/SedovSolution.cpp src/analysis/ShockTube.cpp src/analysis/Totals.cpp
  LINKS billow::io)
billow_room(scenes HOST
  SOURCES src/scenes/Generators.cpp src/scenes/Gresho.cpp src/scenes/KelvinHelmholtz.cpp
          src/scenes/Lattice.cpp src/scenes/Sedov.cpp src/scenes/ShearFlows.cpp
          src/scenes/ShockTube.cpp
  LINKS billow::io)
billow_room(app HOST
  SOURCES src/app/Analyse.cpp src/app/BuildInfo.cpp src/app/Factory.cpp src/app/ReadOptions.cpp
          src/app/Simulation.cpp src/app/Stepper.cpp src/app/StopSignal.cpp
  LINKS billow::integrate billow::analysis billow::scenes)
target_compile_definitions(billow_app PRIVATE BILLOW_VERSION="${PROJECT_VERSION}")
if(BILLOW_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports a use of an uninitialised vector inside Eigen's AVX-512 matrix-vector
  # product (avx512fintrin.h), a known false positive of its inlined intrinsics.
  set_source_files_properties(src/analysis/ErfFit.cpp PROPERTIES COMPILE_OPTIONS
                                                                 -Wno-maybe-uninitialized)
endif()

# The embedded default deck.
file(READ ${PROJECT_SOURCE_DIR}/inputs/default/lattice.yaml BILLOW_DEFAULT_DECK)
configure_file(src/app/DefaultDeck.hpp.in ${PROJECT_BINARY_DIR}/generated/app/DefaultDeck.hpp @ONLY)

add_executable(billow src/app/main.cpp)
target_include_directories(billow PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(billow PRIVATE billow::app billow_warnings)
billow_precompiled_headers(billow)

if(BILLOW_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BILLOW_ENABLE_BENCHMARKS)
  add_subdirectory(perf)
endif()
