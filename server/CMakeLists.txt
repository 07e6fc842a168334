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

add_library(riser_server STATIC
  api.cpp
  api_files.cpp
  api_service.cpp
  daemon.cpp
  frame_slot.cpp
  http_session.cpp
  listener.cpp
  problem.cpp
  registry.cpp
  request_target.cpp
  router.cpp
  run_manager.cpp
  stream_session.cpp
  subscription.cpp
  ${openapi_source}
)
target_link_libraries(riser_server PUBLIC riser_run Threads::Threads Boost::headers
                                          riser_compiler_options
                                   PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
target_compile_definitions(riser_server PUBLIC BOOST_BEAST_USE_STD_STRING_VIEW)
# GCC 12 at -O2 reports null dereferences inside Asio's inlined scheduler and shared_ptr code
# (false positives in the library's headers, not in ours).
set_source_files_properties(daemon.cpp http_session.cpp listener.cpp stream_session.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

add_executable(riserd riserd.cpp)
target_link_libraries(riserd PRIVATE riser_server)
