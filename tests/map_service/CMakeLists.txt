# Tests of the map-tile service: unit tests of the pure parts, in-process DDS tests, and
# multi-process tests with a real duloc-mapserver and several duloc-tilefetch clients.
add_library(duloc_map_service_test_support STATIC map_service_support.cpp)
target_include_directories(duloc_map_service_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duloc_map_service_test_support PUBLIC duloc_map_tiles duloc_process)
duloc_target_defaults(duloc_map_service_test_support)

if(DULOC_BUILD_BENCHMARKS)
  add_executable(bench_map_service bench/bench_map_service.cpp)
  target_link_libraries(bench_map_service PRIVATE duloc_map_service_test_support duloc_wire CLI11::CLI11
                                                  nlohmann_json::nlohmann_json)
  target_compile_definitions(bench_map_service PRIVATE
    DULOC_MAPSERVER_BIN="$<TARGET_FILE:duloc-mapserver>"
    DULOC_TILEFETCH_BIN="$<TARGET_FILE:duloc-tilefetch>")
  add_dependencies(bench_map_service duloc-mapserver duloc-tilefetch)
  duloc_target_defaults(bench_map_service)
endif()

duloc_add_test(test_map_service_unit
  SOURCES test_catalog_and_requests.cpp test_client_parts.cpp test_dir_client.cpp
          test_fetch_scheduler.cpp test_reply_assembler.cpp test_test_domain.cpp
  LIBS duloc_map_service duloc_tile_client duloc_map_service_test_support
  LABELS unit)

duloc_add_test(test_map_service_dds
  SOURCES test_map_service_dds.cpp test_dds_qos.cpp test_dds_transport.cpp
  LIBS duloc_map_service duloc_tile_client duloc_map_service_test_support
  LABELS dds)
target_compile_definitions(test_map_service_dds PRIVATE DULOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

duloc_add_test(test_map_service_processes
  SOURCES test_map_service_processes.cpp
  LIBS duloc_map_service_test_support nlohmann_json::nlohmann_json
  LABELS process)
target_compile_definitions(test_map_service_processes PRIVATE
  DULOC_MAPSERVER_BIN="$<TARGET_FILE:duloc-mapserver>"
  DULOC_TILEFETCH_BIN="$<TARGET_FILE:duloc-tilefetch>")
add_dependencies(test_map_service_processes duloc-mapserver duloc-tilefetch)
