# DDS-Security: material made by deploy/security/make-fleet-security.sh, the start-up checks and
# clear errors of the programs, and a secured fleet of real processes against outsiders.
add_library(duloc_security_test_support STATIC security_support.cpp)
target_include_directories(duloc_security_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duloc_security_test_support PUBLIC duloc_wire duloc_process)
target_compile_definitions(duloc_security_test_support PRIVATE
  DULOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
duloc_target_defaults(duloc_security_test_support)

duloc_add_test(test_security_start
  SOURCES test_security_start.cpp
  LIBS duloc_security_test_support duloc_map_service_test_support
  LABELS process)
target_compile_definitions(test_security_start PRIVATE
  DULOC_MAPSERVER_BIN="$<TARGET_FILE:duloc-mapserver>")
add_dependencies(test_security_start duloc-mapserver)

pkg_check_modules(SECURITY_TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
duloc_add_test(test_security_fleet
  SOURCES test_security_fleet.cpp
  LIBS duloc_security_test_support duloc_monitor_test_processes PkgConfig::SECURITY_TEST_HTTPLIB
       nlohmann_json::nlohmann_json
  LABELS dds process)
target_compile_definitions(test_security_fleet PRIVATE
  DULOC_TILEFETCH_BIN="$<TARGET_FILE:duloc-tilefetch>")
add_dependencies(test_security_fleet duloc-mapserver duloc-monitor duloc-tilefetch)
