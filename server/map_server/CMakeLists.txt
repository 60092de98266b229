# The map-tile service.
#   duloc_map_service: the MapServer role over a TileSource (map_tiles' tile store through an adapter).
#   duloc-mapserver: the program.
add_library(duloc_map_service
  src/map_server.cpp
  src/request_check.cpp
  src/request_intake.cpp
  src/tile_bytes_cache.cpp)
target_include_directories(duloc_map_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_map_service PUBLIC duloc_wire duloc_map_tiles)
duloc_target_defaults(duloc_map_service)

add_executable(duloc-mapserver app/duloc_mapserver_main.cpp)
target_link_libraries(duloc-mapserver PRIVATE duloc_map_service duloc_process CLI11::CLI11)
duloc_target_defaults(duloc-mapserver)
