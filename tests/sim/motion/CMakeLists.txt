# Tests of the simulator's motion module (duloc_sim_motion) on hand-made lane grids.
duloc_add_test(test_sim_motion
  SOURCES test_geometry.cpp test_route.cpp test_vehicle_trajectory.cpp test_imu.cpp
          test_strapdown.cpp test_ground_truth.cpp test_traffic.cpp
  LIBS duloc_sim_motion)

# bench_sim_motion: not a test; run by hand to measure evaluation and planning cost.
if(DULOC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_sim_motion bench_motion.cpp)
    target_link_libraries(bench_sim_motion PRIVATE duloc_sim_motion benchmark::benchmark)
    duloc_target_defaults(bench_sim_motion)
  endif()
endif()
