# The daemon's library: HTTP routes, WebSocket streaming, run manager, registry. It knows physics
# only through the case schema and the frame layout.
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(riser_server STATIC frame_slot.cpp registry.cpp run_manager.cpp)
target_link_libraries(riser_server PUBLIC riser_run Threads::Threads riser_compiler_options
                                   PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
