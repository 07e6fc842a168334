# The daemon: riser_server (HTTP routes, WebSocket streaming, run manager, registry) and riserd.
# It knows physics only through the case schema and the frame layout. Boost.Beast stays in
# listener, http_session, stream_session and daemon.
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost 1.81 REQUIRED)

set(openapi_source ${CMAKE_CURRENT_BINARY_DIR}/openapi_embedded.cpp)
add_custom_command(
  OUTPUT ${openapi_source}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/openapi.json -DOUTPUT=${openapi_source}
          -DNAME=openapi_document -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the OpenAPI document")

list(TRANSFORM RISER_API_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE api_sources)
add_library(riser_server STATIC
  ${api_sources}
  daemon.cpp
  http_session.cpp
  in_process_executor.cpp
  listener.cpp
  slurm_executor.cpp
  slurm_job.cpp
  slurm_queue.cpp
  subprocess.cpp
  stream_session.cpp
  ${openapi_source}
)
target_link_libraries(riser_server PUBLIC riser_run riser_study Threads::Threads Boost::headers
                                          riser_compiler_options
                                   PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
# GCC 12 at -O2 reports null dereferences inside Asio's inlined scheduler and shared_ptr code
# (false positives in the library's headers, not in ours).
set_source_files_properties(daemon.cpp http_session.cpp listener.cpp stream_session.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# UBSan's vptr check first probes the vtable's memory by writing it into a pipe (sanitizer_common's
# IsAccessibleMemoryRange), and takes a failed pipe() for an invalid vptr. riserd is built to go on
# serving when it is out of descriptors (EMFILE), and there the check would report each first
# virtual call on a type (Asio's error categories) as undefined behaviour. The daemon is checked
# for every other kind.
# Set on the sources, whose options come after the sanitizer flags of riser_compiler_options.
if("undefined" IN_LIST RISER_SANITIZER)
  get_target_property(server_sources riser_server SOURCES)
  set_property(SOURCE ${server_sources} APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

add_executable(riserd riserd.cpp)
target_link_libraries(riserd PRIVATE riser_server)
