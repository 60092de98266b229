# duloc_tile_client: the agent-side tile client (selection, fetch with retries, hash checks, LRU,
# local-directory fallback) over the map-tile service; no estimator dependency.
# duloc-tilefetch: a small client program that fetches tiles and checks them (tests, benchmarks).
add_library(duloc_tile_client
  src/dds_tile_transport.cpp
  src/dir_tile_transport.cpp
  src/fetch_scheduler.cpp
  src/fetch_scheduler_tick.cpp
  src/reply_assembler.cpp
  src/reply_status.cpp
  src/retry_policy.cpp
  src/tile_client.cpp
  src/tile_client_worker.cpp
  src/tile_lru.cpp
  src/tile_selection.cpp
  src/tile_verify.cpp)
target_include_directories(duloc_tile_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_tile_client PUBLIC duloc_wire duloc_map_tiles Eigen3::Eigen
                                        PRIVATE Threads::Threads)
duloc_target_defaults(duloc_tile_client)

add_executable(duloc-tilefetch app/duloc_tilefetch_main.cpp)
target_link_libraries(duloc-tilefetch PRIVATE duloc_tile_client CLI11::CLI11 nlohmann_json::nlohmann_json)
duloc_target_defaults(duloc-tilefetch)
