# Tests of the fleet monitor: unit tests of the core (rules, coverage, model, JSON) with an
# injected clock.
duloc_add_test(test_monitor_core
  SOURCES test_alert_latch.cpp test_drift_rule.cpp test_map_stale_rule.cpp test_vehicle_rules.cpp
          test_coverage_area.cpp test_fleet_model.cpp test_snapshot_json.cpp
  LIBS duloc_fleet_monitor_core)
target_include_directories(test_monitor_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
