duloc_add_test(test_core SOURCES test_so3.cpp test_state.cpp test_process_model.cpp test_measurements.cpp
               test_local_map.cpp test_local_map_plane.cpp
               test_iterated_update.cpp test_sweep_pipeline.cpp
               LIBS duloc_core)
