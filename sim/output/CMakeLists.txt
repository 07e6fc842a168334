# HDF5 and XDMF output (riser_output): plain data in, files out. It knows nothing of the physics
# classes; the HDF5 C API stays behind its .cpp files and the internal hdf5_file.hpp.
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(riser_output STATIC
  atomic_file.cpp
  hdf5_file.cpp
  output_error.cpp
  results.cpp
  study_results.cpp
  snapshot.cpp
  value_checks.cpp
  xdmf_index.cpp
)
target_include_directories(riser_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riser_output
  PUBLIC riser_compiler_options
  PRIVATE hdf5::hdf5)

# For the tests of the internal headers (hdf5_file.hpp), which include hdf5.h.
add_library(riser_output_internals INTERFACE)
target_link_libraries(riser_output_internals INTERFACE riser_output hdf5::hdf5)
