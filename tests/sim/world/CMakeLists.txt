# Tests of duloc_sim_world: beam model, world generation, day changes, world.json, scene, LiDAR, actors.
duloc_add_test(test_sim_world
  SOURCES test_vlp16.cpp test_world_generation.cpp test_day_changes.cpp test_world_json.cpp
          test_port_scene.cpp test_lidar_simulator.cpp test_world_actors.cpp test_port_features.cpp
          test_lidar_realism.cpp
  LIBS duloc_sim_world nlohmann_json::nlohmann_json
  LABELS unit)

# bench_sim_world: not a test; run by hand to measure rays/s and instance update + commit cost.
duloc_add_benchmark(bench_sim_world SOURCES bench_world.cpp LIBS duloc_sim_world)
