# duloc_fleet_dds: the fleet topics (names, QoS, conversions between the estimator's types and the
# IDL types), shared by the vehicles' agents and the fleet monitor.
add_library(duloc_fleet_dds src/fleet_qos.cpp)
target_include_directories(duloc_fleet_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_fleet_dds PUBLIC duloc_fleet_msgs duloc_ros2_msgs fastrtps fastcdr)
duloc_target_defaults(duloc_fleet_dds)
