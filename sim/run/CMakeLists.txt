# The run of a case with its files (riser_run): drives sim's Simulation and writes through
# riser_output. The CLI and the daemon both use it.
add_library(riser_run STATIC
  case_run.cpp
  checkpoint_file.cpp
  frame.cpp
  progress_file.cpp
  results_summary.cpp
  run_directory.cpp
  series_csv.cpp
  steady_state_output.cpp
  time_mean_output.cpp
  snapshot_of.cpp
)
target_link_libraries(riser_run PUBLIC riser_sim riser_output riser_compiler_options
                          PRIVATE nlohmann_json::nlohmann_json)
