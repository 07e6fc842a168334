# libFuzzer targets for what reads untrusted text: the case reader, the merge patch, the
# request-target decoder and a viewer's subscription messages. A project of its own, configured with clang (Debian's clang-14), built
# with -fsanitize=fuzzer,address,undefined; fuzz/run.sh configures, builds and runs it, and the
# CTest label fuzz runs that for a short bounded time.
cmake_minimum_required(VERSION 3.25)
project(riser_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nlohmann_json 3.11 REQUIRED)
get_filename_component(RISER_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

set(sanitize -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
             -fno-omit-frame-pointer -g -O1)

# The presets, embedded as riser embeds them (the merge patch starts from one).
file(GLOB preset_paths RELATIVE ${RISER_SOURCE_DIR}/configs ${RISER_SOURCE_DIR}/configs/*/*.json)
set(presets_source ${CMAKE_CURRENT_BINARY_DIR}/presets_embedded.cpp)
add_custom_command(
  OUTPUT ${presets_source}
  COMMAND ${CMAKE_COMMAND} -DCONFIG_DIR=${RISER_SOURCE_DIR}/configs -DOUTPUT=${presets_source}
          "-DFILES=${preset_paths}" -P ${RISER_SOURCE_DIR}/cmake/EmbedPresets.cmake
  VERBATIM)

add_library(riser_case_fuzzed STATIC
  ${RISER_SOURCE_DIR}/sim/case/case.cpp
  ${RISER_SOURCE_DIR}/sim/case/case_description.cpp
  ${RISER_SOURCE_DIR}/sim/case/case_error.cpp
  ${RISER_SOURCE_DIR}/sim/case/case_json.cpp
  ${RISER_SOURCE_DIR}/sim/case/case_validation.cpp
  ${RISER_SOURCE_DIR}/sim/case/json_reader.cpp
  ${RISER_SOURCE_DIR}/sim/case/json_writer.cpp
  ${RISER_SOURCE_DIR}/sim/case/presets.cpp
  ${RISER_SOURCE_DIR}/sim/models/boundary/inflow_profile.cpp
  ${RISER_SOURCE_DIR}/sim/particles/overlap_check.cpp
  ${RISER_SOURCE_DIR}/server/request_target.cpp
  ${RISER_SOURCE_DIR}/server/subscription.cpp
  ${RISER_SOURCE_DIR}/sim/run/frame.cpp
  ${presets_source})
target_include_directories(riser_case_fuzzed PUBLIC ${RISER_SOURCE_DIR})
target_compile_options(riser_case_fuzzed PUBLIC ${sanitize})
target_link_libraries(riser_case_fuzzed PUBLIC nlohmann_json::nlohmann_json)
target_link_options(riser_case_fuzzed PUBLIC -fsanitize=fuzzer,address,undefined)

foreach(name case_reader merge_patch request_target subscription)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE riser_case_fuzzed)
endforeach()
