# map_tiles tests: tile ids, codec round trips and rejection of bad tiles, voxel planes,
# manifest JSON, the directory store (atomic writes, versions), the tiler, and duloc-tiler run
# as a process. The codec tests forge tiles with the library's internal header writer.
duloc_add_test(test_map_tiles
  SOURCES test_tile_id.cpp test_tile_codec.cpp test_plane_fit.cpp test_manifest.cpp
    test_tile_store.cpp test_store_crash.cpp test_tiler.cpp test_tile_change.cpp
  LIBS duloc_map_tiles duloc_process PkgConfig::ZSTD nlohmann_json::nlohmann_json Eigen3::Eigen
  LABELS process)
target_include_directories(test_map_tiles PRIVATE ${PROJECT_SOURCE_DIR}/map_tiles/src)

duloc_add_test(test_map_tiles_cli
  SOURCES test_tiler_cli.cpp
  LIBS duloc_map_tiles duloc_process nlohmann_json::nlohmann_json Eigen3::Eigen
  LABELS process)
target_compile_definitions(test_map_tiles_cli PRIVATE DULOC_TILER_EXE="$<TARGET_FILE:duloc-tiler>")
add_dependencies(test_map_tiles_cli duloc-tiler)

# The fuzzers, when clang built them: a short run from a seed corpus of real tiles and
# manifests (written fresh by make_seed_corpus; libFuzzer adds what it finds to a scratch copy).
if(TARGET fuzz_tile_decoder AND TARGET fuzz_manifest)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  add_test(NAME map_tiles_fuzz_seed_corpus COMMAND make_seed_corpus ${corpus})
  set_tests_properties(map_tiles_fuzz_seed_corpus PROPERTIES FIXTURES_SETUP map_tiles_corpus
                       LABELS fuzz)
  get_target_property(fuzz_decoder_exe fuzz_tile_decoder DULOC_EXECUTABLE)
  get_target_property(fuzz_manifest_exe fuzz_manifest DULOC_EXECUTABLE)
  add_test(NAME map_tiles_fuzz_tile_decoder
           COMMAND ${fuzz_decoder_exe} -max_total_time=20 -timeout=10 -rss_limit_mb=2048
                   ${corpus}/tile)
  add_test(NAME map_tiles_fuzz_manifest
           COMMAND ${fuzz_manifest_exe} -max_total_time=10 -timeout=10 -rss_limit_mb=2048
                   ${corpus}/manifest)
  set_tests_properties(map_tiles_fuzz_tile_decoder map_tiles_fuzz_manifest PROPERTIES
                       FIXTURES_REQUIRED map_tiles_corpus TIMEOUT 120 LABELS fuzz)
endif()

# bench_map_tiles: not a test; run by hand for docs/BENCHMARKS.md (tiler throughput, 1 MB tile
# encode/decode).
duloc_add_benchmark(bench_map_tiles SOURCES bench_map_tiles.cpp LIBS duloc_map_tiles Eigen3::Eigen)
