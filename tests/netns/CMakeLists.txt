# Network faults in network namespaces (tests/README.md, "Network namespaces"): the harness
# (NetnsLab: namespaces, veth pairs to a bridge, nft faults) and the product under a cut link,
# packet loss and a map server killed mid-reply. Run as root with iproute2 and nftables; elsewhere
# every case is skipped with the reason.
pkg_check_modules(NETNS_TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(duloc_netns_test_support STATIC netns_lab.cpp netns_processes.cpp)
target_include_directories(duloc_netns_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duloc_netns_test_support
  PUBLIC duloc_map_service_test_support duloc_process GTest::gtest nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::NETNS_TEST_HTTPLIB)
duloc_target_defaults(duloc_netns_test_support)

duloc_add_test(test_netns_lab
  SOURCES test_netns_lab.cpp
  LIBS duloc_netns_test_support
  LABELS process netns)

duloc_add_test(test_network_faults
  SOURCES fleet_in_namespaces.cpp test_agent_partition.cpp test_packet_loss.cpp test_server_kill.cpp
  LIBS duloc_netns_test_support duloc_monitor_test_processes duloc_trajectory_io
  LABELS process netns)
target_compile_definitions(test_network_faults PRIVATE
  DULOC_NETNS_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  DULOC_NETNS_YARD_FIXTURE="${CMAKE_BINARY_DIR}/tests/monitor/yard_fixture"
  DULOC_NETNS_DRIVE_FIXTURE="${CMAKE_CURRENT_BINARY_DIR}/drive_fixture"
  DULOC_NETNS_FIXTURE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/make_drive_fixture.sh")
add_dependencies(test_network_faults duloc-agent duloc-mapserver duloc-monitor duloc-tilefetch
                 duloc-sim duloc-mapbuild duloc-tiler)
