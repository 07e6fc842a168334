find_package(benchmark REQUIRED)
add_executable(riser_bench_case bench_case.cpp)
target_link_libraries(riser_bench_case PRIVATE riser_sim benchmark::benchmark benchmark::benchmark_main)

add_executable(riser_bench_collisions bench_collisions.cpp)
target_link_libraries(riser_bench_collisions PRIVATE riser_sim benchmark::benchmark
                                                     benchmark::benchmark_main)

add_executable(riser_bench_linear_solvers bench_linear_solvers.cpp)
target_link_libraries(riser_bench_linear_solvers PRIVATE riser_sim benchmark::benchmark
                                                         benchmark::benchmark_main)

add_executable(riser_bench_gas bench_gas.cpp)
target_link_libraries(riser_bench_gas PRIVATE riser_sim benchmark::benchmark benchmark::benchmark_main)
