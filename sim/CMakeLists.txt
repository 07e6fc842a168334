# The physics library. It knows no HTTP or sockets: the CLI, the daemon and the tests drive it
# the same way. Its loops over particles may share the cores of a run through OpenMP
# (sim/core/parallel_chunks.hpp), except under ThreadSanitizer, which cannot see into libgomp.

list(TRANSFORM RISER_PRESET_FILES PREPEND ${PROJECT_SOURCE_DIR}/configs/ OUTPUT_VARIABLE preset_paths)
set(presets_source ${CMAKE_CURRENT_BINARY_DIR}/presets_embedded.cpp)
add_custom_command(
  OUTPUT ${presets_source}
  COMMAND ${CMAKE_COMMAND} -DCONFIG_DIR=${PROJECT_SOURCE_DIR}/configs -DOUTPUT=${presets_source}
          "-DFILES=${RISER_PRESET_FILES}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedPresets.cmake
  DEPENDS ${preset_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedPresets.cmake
  COMMENT "Embedding the preset cases of configs/"
  VERBATIM)

list(TRANSFORM RISER_CASE_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE case_sources)
add_library(riser_sim STATIC
  ${case_sources}
  accuracy/references.cpp
  diagnostics/cluster_measure.cpp
  diagnostics/diagnostics.cpp
  diagnostics/series.cpp
  diagnostics/stationarity.cpp
  diagnostics/steady_state.cpp
  diagnostics/time_mean.cpp
  diagnostics/riser_profiles.cpp
  events/event_queue.cpp
  gas/gas_solver.cpp
  gas/piso_algorithm.cpp
  gas/simple_algorithm.cpp
  gas/momentum_equation.cpp
  gas/pressure_correction.cpp
  gas/linear_solvers.cpp
  models/collision/collision_operator.cpp
  models/collision/contact_group.cpp
  models/coupling/disk_cell_overlap.cpp
  models/coupling/face_weights.cpp
  particle_scene.cpp
  simulation.cpp
  particles/contact_table.cpp
  particles/initial_particles.cpp
  particles/neighbour_grid.cpp
  particles/particle_model.cpp
  particles/particle_store.cpp
  particles/return_leg.cpp
  particles/solids_feed.cpp
  step/collision_sequence.cpp
  step/resting_contacts.cpp
  step/momentum_exchange.cpp
  step/particle_drag.cpp
  step/particle_forces.cpp
  step/porosity_field.cpp
  ${presets_source}
)
target_include_directories(riser_sim PUBLIC ${PROJECT_SOURCE_DIR})
# The version written into results.h5 and results.json, from project() once.
target_compile_definitions(riser_sim PUBLIC RISER_VERSION="${PROJECT_VERSION}")
target_link_libraries(riser_sim
  PUBLIC riser_compiler_options
  PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen)
if(NOT "thread" IN_LIST RISER_SANITIZER)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_link_libraries(riser_sim PUBLIC OpenMP::OpenMP_CXX)
endif()

add_subdirectory(output)
add_subdirectory(run)
add_subdirectory(accuracy)
add_subdirectory(study)

add_executable(riser cli/riser.cpp cli/progress_bar.cpp cli/progress_file_writer.cpp cli/bench_command.cpp cli/study_command.cpp)
target_link_libraries(riser PRIVATE riser_run riser_accuracy riser_study nlohmann_json::nlohmann_json)
# `riser bench` runs the report script from beside its executable.
configure_file(${PROJECT_SOURCE_DIR}/bench/speed_vs_error_report.py
               ${CMAKE_CURRENT_BINARY_DIR}/speed_vs_error_report.py COPYONLY)
