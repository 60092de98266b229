# duloc_fleet_dds: the fleet topics (names, QoS, topic lookup on a shared participant, the
# vehicle's writers, conversions between pose estimates and the wire types), shared by the
# vehicles' agents and the fleet monitor.
add_library(duloc_fleet_dds
  src/fleet_qos.cpp
  src/fleet_topic.cpp
  src/pose_conversions.cpp
  src/vehicle_publisher.cpp)
target_include_directories(duloc_fleet_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_fleet_dds PUBLIC duloc_common duloc_fleet_msgs duloc_ros2_msgs
                                             Eigen3::Eigen fmt::fmt fastrtps fastcdr)
duloc_target_defaults(duloc_fleet_dds)
