# libFuzzer targets for what reads untrusted text: the case reader, the merge patch, the
# request-target decoder, a viewer's subscription messages, the router with the API's handlers
# behind it, and the study reader. A project of its own, configured with clang (Debian's clang-14), built
# with -fsanitize=fuzzer,address,undefined; fuzz/run.sh configures, builds and runs it, and the
# CTest label fuzz runs that for a short bounded time.
cmake_minimum_required(VERSION 3.25)
project(riser_fuzz LANGUAGES C CXX)  # C: FindHDF5 probes the HDF5 C compiler wrapper
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nlohmann_json 3.11 REQUIRED)
get_filename_component(RISER_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

# Line tables are all a crash's stack needs; full debug information took 8% more of the build.
set(sanitize -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
             -fno-omit-frame-pointer -gline-tables-only -O1)

include(${RISER_SOURCE_DIR}/cmake/RiserSourceLists.cmake)
find_package(SQLite3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

# The presets, embedded as riser embeds them (the merge patch starts from one).
set(presets_source ${CMAKE_CURRENT_BINARY_DIR}/presets_embedded.cpp)
add_custom_command(
  OUTPUT ${presets_source}
  COMMAND ${CMAKE_COMMAND} -DCONFIG_DIR=${RISER_SOURCE_DIR}/configs -DOUTPUT=${presets_source}
          "-DFILES=${RISER_PRESET_FILES}" -P ${RISER_SOURCE_DIR}/cmake/EmbedPresets.cmake
  VERBATIM)
set(openapi_source ${CMAKE_CURRENT_BINARY_DIR}/openapi_embedded.cpp)
add_custom_command(
  OUTPUT ${openapi_source}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${RISER_SOURCE_DIR}/server/openapi.json -DOUTPUT=${openapi_source}
          -DNAME=openapi_document -P ${RISER_SOURCE_DIR}/cmake/EmbedText.cmake
  VERBATIM)

# The case reader and the daemon's transport-free part, with the frame layout they share; the
# simulation itself is not built (the router target's executor runs nothing).
list(TRANSFORM RISER_CASE_SOURCES PREPEND ${RISER_SOURCE_DIR}/ OUTPUT_VARIABLE case_sources)
list(TRANSFORM RISER_API_SOURCES PREPEND ${RISER_SOURCE_DIR}/ OUTPUT_VARIABLE api_sources)
list(TRANSFORM RISER_STUDY_SOURCES PREPEND ${RISER_SOURCE_DIR}/ OUTPUT_VARIABLE study_sources)
add_library(riser_fuzzed STATIC
  ${case_sources} ${api_sources} ${study_sources} ${RISER_SOURCE_DIR}/sim/run/frame.cpp
  ${RISER_SOURCE_DIR}/sim/run/run_directory.cpp ${RISER_SOURCE_DIR}/sim/run/series_csv.cpp
  ${presets_source} ${openapi_source})
target_include_directories(riser_fuzzed PUBLIC ${RISER_SOURCE_DIR})
target_compile_options(riser_fuzzed PUBLIC ${sanitize})
target_link_libraries(riser_fuzzed PUBLIC nlohmann_json::nlohmann_json SQLite::SQLite3 hdf5::hdf5)
target_link_options(riser_fuzzed PUBLIC -fsanitize=fuzzer,address,undefined)

foreach(name case_reader merge_patch request_target subscription api_router study_reader)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE riser_fuzzed)
endforeach()
