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

# The daemon under load: a real riserd with viewers attached, and REST latency (needs the tests'
# daemon client, so only when the tests are built).
if(TARGET riser_daemon_client)
  find_package(nlohmann_json REQUIRED)
  add_executable(riser_bench_riserd bench_riserd.cpp)
  target_link_libraries(riser_bench_riserd PRIVATE riser_daemon_client nlohmann_json::nlohmann_json)
  add_dependencies(riser_bench_riserd riserd)
  # GCC 12 at -O2 reports null dereferences inside libstdc++'s inlined streambuf (reading
  # /proc), as it does in the hostile tests: false positives in the library's headers.
  set_source_files_properties(bench_riserd.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
endif()

add_executable(riser_bench_coupled_step bench_coupled_step.cpp)
target_link_libraries(riser_bench_coupled_step PRIVATE riser_sim benchmark::benchmark
                                                       benchmark::benchmark_main)
