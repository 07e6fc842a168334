# Tests. Labels: unit (fast, every run), verification (scenes against analytic and published
# references), cli (the riser tool end to end), schema (the checked-in JSON Schema against an
# independent validator), docs (references point inside the repository), integration (riserd
# end to end), scripts (the API's curl examples), slurm (riserd's Slurm executor against a real
# single-node Slurm), browser (the viewer in Chromium), soak, fuzz, long (validation runs, on
# request only: scripts/test --long), paraview, container.
find_package(GTest REQUIRED)
# The CI build (preset ci) compiles the tests' own sources at -O0: at -O1 with AddressSanitizer
# and UndefinedBehaviorSanitizer they took 617 of its 1104 compile seconds, and -O0 halves that
# (case_json_test.cpp 28.8 s against 14.1 s). Their run time is the simulation's and the daemon's,
# which keep -O1. What -O0 gives up is the warnings that need the optimiser's data flow
# (-Wnull-dereference, -Wmaybe-uninitialized) in test code only.
if(RISER_UNOPTIMISED_TESTS)
  add_compile_options(-O0)
endif()
include(GoogleTest)

function(riser_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE riser_sim GTest::gtest GTest::gtest_main
                                        nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()
function(riser_unit_test name)
  riser_gtest(${name} unit ${ARGN})
endfunction()

riser_unit_test(case_error_test unit/case/case_error_test.cpp)
riser_unit_test(step_count_test unit/case/step_count_test.cpp)
riser_unit_test(species_split_test unit/case/species_split_test.cpp)
riser_unit_test(series_interval_test unit/case/series_interval_test.cpp)
foreach(name study study_summary study_aggregate study_description)
  riser_unit_test(${name}_test unit/study/${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE riser_study)
endforeach()
riser_unit_test(case_json_test unit/case/case_json_test.cpp)
riser_unit_test(case_validation_test unit/case/case_validation_test.cpp)
riser_unit_test(case_schedule_test unit/case/case_schedule_test.cpp)
riser_unit_test(case_steering_test unit/case/case_steering_test.cpp)
riser_unit_test(json_reader_test unit/case/json_reader_test.cpp)
riser_unit_test(presets_test unit/case/presets_test.cpp)
riser_unit_test(case_fuzz_test unit/case/case_fuzz_test.cpp)
riser_unit_test(feed_rate_test unit/models/feed/feed_rate_test.cpp)
riser_unit_test(inflow_profile_test unit/models/boundary/inflow_profile_test.cpp)
riser_unit_test(overlap_check_test unit/particles/overlap_check_test.cpp)
riser_unit_test(collision_operator_test unit/models/collision/collision_operator_test.cpp)
riser_unit_test(contact_group_test unit/models/collision/contact_group_test.cpp)
riser_unit_test(collision_time_test unit/models/collision/collision_time_test.cpp)
riser_unit_test(inelastic_collapse_test unit/models/collision/inelastic_collapse_test.cpp)
riser_unit_test(event_queue_test unit/events/event_queue_test.cpp)
riser_unit_test(neighbour_grid_test unit/particles/neighbour_grid_test.cpp)
riser_unit_test(particle_store_test unit/particles/particle_store_test.cpp)
riser_unit_test(initial_particles_test unit/particles/initial_particles_test.cpp)
riser_unit_test(solids_feed_test unit/particles/solids_feed_test.cpp)
riser_unit_test(return_leg_test unit/particles/return_leg_test.cpp)
riser_unit_test(collision_sequence_test unit/step/collision_sequence_test.cpp)
riser_unit_test(collision_sequence_fuzz_test unit/step/collision_sequence_fuzz_test.cpp)
riser_unit_test(resting_contacts_test unit/step/resting_contacts_test.cpp)
riser_unit_test(staggered_grid_test unit/gas/staggered_grid_test.cpp)
riser_unit_test(linear_solvers_test unit/gas/linear_solvers_test.cpp)
riser_unit_test(gas_solver_test unit/gas/gas_solver_test.cpp)
target_link_libraries(gas_solver_test PRIVATE riser_accuracy)
foreach(name references scenes riser_study accuracy_cost)
  riser_unit_test(${name}_test unit/accuracy/${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE riser_accuracy)
endforeach()
riser_unit_test(disk_cell_overlap_test unit/models/coupling/disk_cell_overlap_test.cpp)
riser_unit_test(branch_free_math_test unit/core/branch_free_math_test.cpp)
riser_unit_test(drag_model_test unit/models/coupling/drag_model_test.cpp)
riser_unit_test(face_weights_test unit/models/coupling/face_weights_test.cpp)
riser_unit_test(self_disturbance_test unit/models/coupling/self_disturbance_test.cpp)
riser_unit_test(porosity_field_test unit/step/porosity_field_test.cpp)
riser_unit_test(momentum_exchange_test unit/step/momentum_exchange_test.cpp)
riser_unit_test(particle_drag_test unit/step/particle_drag_test.cpp)
riser_unit_test(cluster_measure_test unit/diagnostics/cluster_measure_test.cpp)
riser_unit_test(diagnostics_test unit/diagnostics/diagnostics_test.cpp)
riser_unit_test(stationarity_test unit/diagnostics/stationarity_test.cpp)
riser_unit_test(steady_state_test unit/diagnostics/steady_state_test.cpp)
riser_unit_test(time_mean_test unit/diagnostics/time_mean_test.cpp)
riser_unit_test(simulation_test unit/simulation_test.cpp)
riser_unit_test(time_mean_output_test unit/run/time_mean_output_test.cpp)
target_link_libraries(time_mean_output_test PRIVATE riser_run riser_output_internals)
riser_unit_test(case_run_test unit/run/case_run_test.cpp)
target_link_libraries(case_run_test PRIVATE riser_run nlohmann_json::nlohmann_json)
riser_unit_test(frame_test unit/run/frame_test.cpp)
target_link_libraries(frame_test PRIVATE riser_run)
riser_unit_test(run_directory_test unit/run/run_directory_test.cpp)
target_link_libraries(run_directory_test PRIVATE riser_run)
riser_unit_test(progress_file_test unit/run/progress_file_test.cpp)
target_link_libraries(progress_file_test PRIVATE riser_run)
riser_unit_test(results_summary_test unit/run/results_summary_test.cpp)
target_link_libraries(results_summary_test PRIVATE riser_run nlohmann_json::nlohmann_json)
riser_unit_test(run_manager_test unit/server/run_manager_test.cpp)
target_link_libraries(run_manager_test PRIVATE riser_server)
find_package(SQLite3 REQUIRED)
riser_unit_test(registry_test unit/server/registry_test.cpp)
target_link_libraries(registry_test PRIVATE riser_server SQLite::SQLite3)
foreach(name request_target request_origin router frame_slot api api_outputs api_studies
        stream_protocol run_state study_manager slurm_job slurm_queue subprocess)
  riser_unit_test(${name}_test unit/server/${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE riser_server)
endforeach()
target_link_libraries(study_manager_test PRIVATE SQLite::SQLite3)

# Verification scenes against analytic results and published references.
function(riser_verification_test name)
  riser_gtest(${name} verification ${ARGN})
endfunction()
riser_verification_test(oblique_impact_test verification/oblique_impact_test.cpp)
riser_verification_test(granular_cooling_test verification/granular_cooling_test.cpp)
target_link_libraries(granular_cooling_test PRIVATE riser_accuracy)
riser_verification_test(resting_contact_test verification/resting_contact_test.cpp)
riser_verification_test(determinism_test verification/determinism_test.cpp)
riser_verification_test(terminal_velocity_test verification/terminal_velocity_test.cpp)
riser_verification_test(fluidized_bed_test verification/fluidized_bed_test.cpp)
riser_verification_test(self_induced_slip_test verification/self_induced_slip_test.cpp)
riser_verification_test(residence_time_test verification/residence_time_test.cpp)
target_link_libraries(fluidized_bed_test PRIVATE riser_accuracy)

add_subdirectory(unit/output)

# The daemon end to end: a real riserd process on a free loopback port (label integration).
find_package(Boost 1.81 REQUIRED)
add_library(riser_daemon_client STATIC support/daemon_client.cpp)
target_include_directories(riser_daemon_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riser_daemon_client PUBLIC Boost::headers Threads::Threads GTest::gtest
                                                 nlohmann_json::nlohmann_json
                                                 riser_compiler_options)
target_compile_definitions(riser_daemon_client PRIVATE RISERD_PATH="$<TARGET_FILE:riserd>")
set_source_files_properties(support/daemon_client.cpp integration/hostile_test.cpp
                            integration/hostile_second_round_test.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
foreach(name riserd stream crash steering hostile hostile_second_round)
  riser_gtest(${name}_test integration integration/${name}_test.cpp)
  target_link_libraries(${name}_test PRIVATE riser_daemon_client riser_run riser_output_internals)
  add_dependencies(${name}_test riserd)
endforeach()
target_link_libraries(hostile_second_round_test PRIVATE SQLite::SQLite3)

# riserd killed 24 times while a client submits and deletes (label soak, about a minute).
riser_gtest(kill_soak_test soak integration/kill_soak_test.cpp)
target_link_libraries(kill_soak_test PRIVATE riser_daemon_client)
add_dependencies(kill_soak_test riserd)

# The libFuzzer targets (fuzz/): built with clang in a project of their own and run for 12 s
# each in CI (label fuzz, a minute in all), 10 minutes each on request (label long). The short
# run goes beside the other tests: it fuzzes one target at a time, in one process.
add_test(NAME fuzz.short COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run.sh 12 ${CMAKE_BINARY_DIR}/fuzz)
# COST (seconds in the CI build): on a clean clone ctest has no timings of its own yet, and the
# longest tests would start last, after the short ones, with one core idle beside them; with a
# cost they start first.
set_tests_properties(fuzz.short PROPERTIES LABELS fuzz TIMEOUT 600 COST 280)
add_test(NAME fuzz.long COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run.sh 600 ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(fuzz.long PROPERTIES LABELS long TIMEOUT 3600 RUN_SERIAL TRUE)

# Long validation runs, on request (scripts/test --long).
riser_gtest(empty_riser_long_test long verification/empty_riser_long_test.cpp)
riser_gtest(cavity_re400_long_test long verification/cavity_re400_long_test.cpp)
target_link_libraries(cavity_re400_long_test PRIVATE riser_accuracy)
add_test(NAME paper.cases_full_runs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verification/paper_cases_check.py
                 $<TARGET_FILE:riser> ${CMAKE_BINARY_DIR}/paper_runs)
set_tests_properties(paper.cases_full_runs PROPERTIES LABELS long TIMEOUT 14400)

# riserd --executor slurm against a real single-node Slurm that the test starts (label slurm;
# scripts/deps installs slurm-wlm and munge, and scripts/test runs it with the rest).
add_test(NAME slurm.executor
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:riserd>
                 $<TARGET_FILE:riser> ${PROJECT_SOURCE_DIR})
# Not run alone: its jobs compute beside the other tests, and every wait of it is bounded with
# room for that; started early (COST) so that it does not end the suite with a core idle.
set_tests_properties(slurm.executor PROPERTIES LABELS slurm TIMEOUT 900 COST 40)

add_test(NAME scripts.api_walkthrough
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/api_walkthrough.sh $<TARGET_FILE:riserd>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.api_walkthrough PROPERTIES LABELS scripts TIMEOUT 300)

# The browser viewer in Debian's Chromium, driven by playwright-core (label browser); the
# screenshots are kept in build/<preset>/tests/browser/.
if(RISER_BUILD_WEB)
  find_program(RISER_NODE node REQUIRED)
  add_test(NAME browser.viewer
           COMMAND ${RISER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_test.mjs
                   $<TARGET_FILE:riserd> ${RISER_WEB_ROOT} ${RISER_WEB_NODE_MODULES}
                   ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(browser.viewer PROPERTIES LABELS browser TIMEOUT 600 COST 150)
  # The viewer's pure modules under Node's test runner (label unit).
  foreach(name frame json_patch case_schema colour ui study_stats histogram steering_panel)
    add_test(NAME web.${name} COMMAND ${RISER_NODE} --test
             ${CMAKE_CURRENT_SOURCE_DIR}/unit/web/${name}_test.mjs)
    set_tests_properties(web.${name} PROPERTIES LABELS unit TIMEOUT 60)
  endforeach()
endif()

add_test(NAME cli.riser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/riser_cli_test.sh $<TARGET_FILE:riser>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.riser PROPERTIES LABELS cli)
add_test(NAME cli.bench COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_test.sh $<TARGET_FILE:riser>)
set_tests_properties(cli.bench PROPERTIES LABELS cli TIMEOUT 300)
add_test(NAME cli.study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.sh $<TARGET_FILE:riser>)
set_tests_properties(cli.study PROPERTIES LABELS cli TIMEOUT 300)

# The container built from docker/Dockerfile with podman and run (label container, about 10
# minutes: the image compiles riser; on request, scripts/test --label container or --long).
add_test(NAME container.build_and_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/container/container_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(container.build_and_run PROPERTIES LABELS container TIMEOUT 2400 RUN_SERIAL TRUE)

# Every reference in code, comments and docs points inside the repository, and every repository
# path and Markdown link names a file that exists.
add_test(NAME docs.references
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.references PROPERTIES LABELS docs)

add_test(NAME schema.independent_validator
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py ${PROJECT_SOURCE_DIR})
set_tests_properties(schema.independent_validator PROPERTIES LABELS schema)
