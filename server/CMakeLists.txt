# The map-tile service over DDS.
#   duloc_map_dds: participant, topics, QoS (XML or built-in), reply routing, manifest messages;
#                  shared by the server and the agent-side tile client.
#   duloc_map_service: the MapServer role over a TileSource (the tile store through an adapter).
#   duloc-mapserver: the program.
add_library(duloc_map_dds
  src/catalog_msgs.cpp
  src/dds_qos.cpp
  src/map_participant.cpp
  src/reply_filter.cpp
  src/tile_catalog.cpp)
target_include_directories(duloc_map_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_map_dds PUBLIC duloc_common duloc_map_msgs fastrtps fastcdr)
target_compile_definitions(duloc_map_dds PRIVATE DULOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
duloc_target_defaults(duloc_map_dds)

add_library(duloc_map_service
  src/map_server.cpp
  src/request_check.cpp
  src/request_intake.cpp
  src/store_tile_source.cpp
  src/tile_bytes_cache.cpp)
target_link_libraries(duloc_map_service PUBLIC duloc_map_dds duloc_map_tiles)
duloc_target_defaults(duloc_map_service)

add_executable(duloc-mapserver app/duloc_mapserver_main.cpp)
target_link_libraries(duloc-mapserver PRIVATE duloc_map_service duloc_process CLI11::CLI11)
duloc_target_defaults(duloc-mapserver)
add_subdirectory(fleet_dds)
add_subdirectory(monitor)
