duloc_add_test(test_core SOURCES test_so3.cpp test_state.cpp test_process_model.cpp test_measurements.cpp
               test_local_map.cpp test_local_map_plane.cpp
               test_iterated_update.cpp test_sweep_pipeline.cpp test_change_evidence.cpp test_pose_search.cpp
               LIBS duloc_core)

# bench_local_map, bench_prior_map: not tests; run by hand. bench_local_map needs nanoflann (Debian
# libnanoflann-dev) for the baseline.
if(DULOC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  find_package(nanoflann QUIET)
  if(benchmark_FOUND AND nanoflann_FOUND)
    add_executable(bench_local_map bench_local_map.cpp)
    target_link_libraries(bench_local_map PRIVATE duloc_core nanoflann::nanoflann benchmark::benchmark)
    duloc_target_defaults(bench_local_map)
  endif()
  if(benchmark_FOUND)
    add_executable(bench_prior_map bench_prior_map.cpp)
    target_link_libraries(bench_prior_map PRIVATE duloc_core benchmark::benchmark)
    duloc_target_defaults(bench_prior_map)
  endif()
endif()
