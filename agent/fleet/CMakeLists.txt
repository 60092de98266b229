# duloc_agent_fleet: the agent as a member of the fleet: health accumulation into the 1 Hz
# VehicleHealth, sensor sources paced to the clock, the Agent role (estimator + tiles + fleet
# topics over one DDS participant).
add_library(duloc_agent_fleet
  src/health_accumulator.cpp)
target_include_directories(duloc_agent_fleet PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_agent_fleet PUBLIC duloc_agent_runtime duloc_fleet_dds duloc_map_tiles)
duloc_target_defaults(duloc_agent_fleet)
