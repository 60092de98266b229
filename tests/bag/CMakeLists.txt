# Bag module tests: round trips, ROS 2 fixtures, corrupt bags, PointCloud2 layouts, the
# sensor source and the duloc-bag program run as a process.
duloc_add_test(test_bag
  SOURCES test_bag_roundtrip.cpp test_ros_fixture.cpp test_bag_corrupt.cpp
  LIBS duloc_bag SQLite::SQLite3 PkgConfig::ZSTD yaml-cpp)
