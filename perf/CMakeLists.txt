# Benchmarks (never run as tests with timing assertions).
find_package(benchmark REQUIRED)
add_executable(billow_bench_neighbors NeighborBuild.cpp)
target_link_libraries(billow_bench_neighbors PRIVATE billow::core benchmark::benchmark billow_warnings)
add_executable(billow_bench_sph SphStep.cpp)
target_link_libraries(billow_bench_sph PRIVATE billow::core benchmark::benchmark billow_warnings)
add_executable(billow_bench_mfm MfmStep.cpp)
target_link_libraries(billow_bench_mfm PRIVATE billow::core benchmark::benchmark billow_warnings)
