# The fleet's services: the map-tile server and the fleet monitor (roles over the wire layer).
add_subdirectory(map_server)
add_subdirectory(monitor)
