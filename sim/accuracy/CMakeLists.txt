# The accuracy-cost matrix of `riser bench` (riser_accuracy): the verification scenes with their cost knobs, the reference-riser study and the scaling runs.
# (references.cpp, the reference solutions, is in riser_sim, for the tests too.)
add_library(riser_accuracy STATIC
  accuracy_cost.cpp
  riser_study.cpp
  scenes.cpp
)
target_link_libraries(riser_accuracy
  PUBLIC riser_sim riser_compiler_options
  PRIVATE nlohmann_json::nlohmann_json)
