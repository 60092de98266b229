# The port simulator: base types (terrain, lanes, rig), world + LiDAR ray casting, vehicle
# motion + IMU, and the duloc-sim program that records bags.
add_subdirectory(base)
add_subdirectory(world)
add_subdirectory(motion)
add_subdirectory(app)
