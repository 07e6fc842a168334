cmake_minimum_required(VERSION 3.25)
# C only for the configure-time probes of FindHDF5; all of riser is C++.
project(riser VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RISER_WERROR "Treat compiler warnings as errors" OFF)
option(RISER_BUILD_TESTS "Build the tests" ON)
option(RISER_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(RISER_BUILD_WEB "Assemble the browser viewer (needs npm)" ON)
option(RISER_UNOPTIMISED_TESTS
       "Compile the tests' own sources at -O0; the code they test keeps the build's flags" OFF)
set(RISER_SANITIZER "none" CACHE STRING "Sanitizers: none, address, undefined, address;undefined, thread")
set_property(CACHE RISER_SANITIZER PROPERTY STRINGS none address undefined "address;undefined" thread)

include(cmake/RiserCompilerOptions.cmake)
include(cmake/RiserSourceLists.cmake)

find_package(nlohmann_json 3.11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(sim)
add_subdirectory(server)
if(RISER_BUILD_WEB)
  add_subdirectory(web)
endif()

if(RISER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RISER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

find_program(RISER_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(RISER_CLANG_FORMAT)
  file(GLOB_RECURSE riser_format_sources CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/sim/*.hpp ${PROJECT_SOURCE_DIR}/sim/*.cpp
       ${PROJECT_SOURCE_DIR}/server/*.hpp ${PROJECT_SOURCE_DIR}/server/*.cpp
       ${PROJECT_SOURCE_DIR}/tests/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.cpp
       ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
  add_custom_target(check-format
    COMMAND ${RISER_CLANG_FORMAT} --dry-run --Werror ${riser_format_sources}
    COMMENT "Checking formatting with clang-format" VERBATIM)
  add_custom_target(format
    COMMAND ${RISER_CLANG_FORMAT} -i ${riser_format_sources}
    COMMENT "Formatting with clang-format" VERBATIM)
endif()
