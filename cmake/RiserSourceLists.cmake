# Source lists that the main build and the fuzz project (fuzz/CMakeLists.txt) share: the fuzz
# project compiles the parts that read untrusted text again with clang and libFuzzer. Paths are
# relative to the source directory.

# Every preset in configs/ (relative to configs/), listed (not globbed) so that adding one is a reviewed change;
# tests/unit/case/presets_test.cpp checks that this list and the directory agree.
set(RISER_PRESET_FILES
  paper/elastic.json
  paper/inelastic.json
  paper/low_porosity_exponent.json
  paper/binary_size.json
  paper/binary_density.json
  paper/binary_size_density.json
  paper/binary_high_velocity.json
  operation/closed_loop.json
  operation/gas_ramp.json
  verify/settling_sand.json
  verify/settling_alumina.json
  verify/oblique_wall_impact.json
  verify/granular_gas_cooling.json
  verify/resting_bed.json
  verify/bouncing_column.json
  verify/poiseuille_channel.json
  verify/lid_driven_cavity.json
  verify/packed_bed_rising_gas.json
  verify/empty_riser.json
)
# The case reader and its validation, the presets' table, and what validation calls.
set(RISER_CASE_SOURCES
  sim/case/case.cpp
  sim/case/case_checks.cpp
  sim/case/case_description.cpp
  sim/case/case_error.cpp
  sim/case/case_json.cpp
  sim/case/case_schedule.cpp
  sim/case/case_steering.cpp
  sim/case/case_validation.cpp
  sim/case/check_domain.cpp
  sim/case/check_particles.cpp
  sim/case/check_time.cpp
  sim/case/json_reader.cpp
  sim/case/json_writer.cpp
  sim/case/presets.cpp
  sim/case/series_interval.cpp
  sim/case/species_split.cpp
  sim/case/step_count.cpp
  sim/models/boundary/inflow_profile.cpp
  sim/particles/overlap_check.cpp
)

# The daemon without its transport: the API's handlers and router, the request-target decoder and
# the cross-site checks,
# the run manager and its registry, the study manager, the frame slots and the viewers'
# subscription messages.
set(RISER_API_SOURCES
  server/api.cpp
  server/api_catalogue.cpp
  server/api_health.cpp
  server/api_outputs.cpp
  server/api_runs.cpp
  server/api_static.cpp
  server/api_studies.cpp
  server/frame_slot.cpp
  server/problem.cpp
  server/registry.cpp
  server/request_origin.cpp
  server/request_target.cpp
  server/router.cpp
  server/run_manager.cpp
  server/run_state.cpp
  server/stream_protocol.cpp
  server/study_manager.cpp
)
# What the daemon's studies read and write: the study reader, its statistics (with the block
# averaging of stationarity.cpp) and the HDF5 output they are written with.
set(RISER_STUDY_SOURCES
  sim/diagnostics/stationarity.cpp
  sim/output/atomic_file.cpp
  sim/output/hdf5_file.cpp
  sim/output/output_error.cpp
  sim/output/results.cpp
  sim/output/study_results.cpp
  sim/output/value_checks.cpp
  sim/study/study.cpp
  sim/study/study_aggregate.cpp
  sim/study/study_description.cpp
  sim/study/study_summary.cpp
)
