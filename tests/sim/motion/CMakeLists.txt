# Tests of the simulator's motion module (duloc_sim_motion) on hand-made lane grids.
duloc_add_test(test_sim_motion
  SOURCES test_geometry.cpp test_route.cpp test_vehicle_trajectory.cpp test_imu.cpp
          test_strapdown.cpp test_ground_truth.cpp test_traffic.cpp test_body_motion.cpp
          test_ins_noise.cpp test_rtk_ins_model.cpp test_true_rig.cpp test_sensor_clocks.cpp
          test_imu_error_model.cpp
  LIBS duloc_sim_motion
  LABELS unit)

# bench_sim_motion: not a test; run by hand to measure evaluation and planning cost.
duloc_add_benchmark(bench_sim_motion SOURCES bench_motion.cpp LIBS duloc_sim_motion)
