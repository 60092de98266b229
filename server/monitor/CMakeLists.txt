# The fleet monitor.
#   duloc_fleet_monitor_core: the FleetModel and its rules (no DDS, no HTTP; clock injected).
#   duloc_fleet_monitor: the FleetMonitor role over DDS and the dashboard's HTTP server.
#   duloc-monitor: the program.
find_package(CGAL REQUIRED)

add_library(duloc_fleet_monitor_core
  src/alert.cpp
  src/alert_book.cpp
  src/alert_latch.cpp
  src/coverage_area.cpp
  src/drift_rule.cpp
  src/fleet_model.cpp
  src/map_stale_rule.cpp
  src/offline_rule.cpp
  src/out_of_map_rule.cpp
  src/outdated_tile_rule.cpp
  src/report_check.cpp
  src/reports.cpp
  src/sensor_fault_rule.cpp
  src/snapshot_json.cpp)
target_include_directories(duloc_fleet_monitor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_fleet_monitor_core
  PUBLIC duloc_common nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL)
duloc_target_defaults(duloc_fleet_monitor_core)
