# Benchmarks (never run as tests with timing assertions).
find_package(benchmark REQUIRED)
add_executable(billow_bench_neighbors NeighborBuild.cpp)
target_link_libraries(billow_bench_neighbors PRIVATE billow::app benchmark::benchmark billow_warnings)
add_executable(billow_bench_sph SphStep.cpp)
target_link_libraries(billow_bench_sph PRIVATE billow::app benchmark::benchmark billow_warnings)
add_executable(billow_bench_mfm MfmStep.cpp)
target_link_libraries(billow_bench_mfm PRIVATE billow::app benchmark::benchmark billow_warnings)
# The accuracy-cost sweep (perf/pareto) runs the validation harness of tests/support.
if(TARGET billow_validation_support)
  add_executable(billow_pareto Pareto.cpp)
  target_link_libraries(billow_pareto PRIVATE billow_validation_support billow_warnings)
endif()
# Kokkos Tools library timing kernels and regions by label (perf/tools/KernelTimer.cpp).
add_library(billow_kernel_timer SHARED tools/KernelTimer.cpp)
target_link_libraries(billow_kernel_timer PRIVATE billow_warnings)
set_target_properties(billow_kernel_timer PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
