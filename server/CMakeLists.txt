# The daemon's library: HTTP routes, WebSocket streaming, run manager, registry. It knows physics
# only through the case schema and the frame layout. Empty until the daemon lands; it is declared
# now so that the targets other code links against exist from the start.
add_library(riser_server INTERFACE)
target_link_libraries(riser_server INTERFACE riser_sim)
