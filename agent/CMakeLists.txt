# The vehicle side: the core estimator library (no DDS, ROS, bag or file I/O) and, around it,
# the duloc-agent role.
add_subdirectory(core)
add_subdirectory(runtime)
add_subdirectory(app)
add_subdirectory(tile_client)
add_subdirectory(fleet)
