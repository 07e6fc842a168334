# Studies (riser_study): a base case x variations x seeds, read and validated as a whole, and the
# statistics of its runs as means over seeds with their standard errors. `riser study` runs them.
add_library(riser_study STATIC
  study.cpp
  study_aggregate.cpp
  study_description.cpp
  study_summary.cpp
)
target_link_libraries(riser_study
  PUBLIC riser_run riser_compiler_options
  PRIVATE nlohmann_json::nlohmann_json)
