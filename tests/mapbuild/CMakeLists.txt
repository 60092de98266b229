# Map-builder tests: the algorithm on ray-cast scenes (deskew, INS noise, free space, ground,
# voxel filter, builder, refinement), and duloc-mapbuild on a simulated yard survey.
duloc_add_test(test_mapbuild
  SOURCES synthetic_scene.cpp test_deskew.cpp test_ins_noise.cpp test_free_space_grid.cpp test_ground_grid.cpp
          test_voxel_filter.cpp test_map_builder.cpp test_scan_refiner.cpp
  LIBS duloc_mapbuild)
