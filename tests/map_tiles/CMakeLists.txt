# map_tiles tests: tile ids, codec round trips and rejection of bad tiles, voxel planes,
# manifest JSON, the directory store (atomic writes, versions), the tiler, and duloc-tiler run
# as a process. The codec tests forge tiles with the library's internal header writer.
duloc_add_test(test_map_tiles
  SOURCES test_tile_id.cpp test_tile_codec.cpp test_plane_fit.cpp test_manifest.cpp
    test_tile_store.cpp test_tiler.cpp
  LIBS duloc_map_tiles PkgConfig::ZSTD nlohmann_json::nlohmann_json Eigen3::Eigen)
target_include_directories(test_map_tiles PRIVATE ${PROJECT_SOURCE_DIR}/map_tiles/src)

duloc_add_test(test_map_tiles_cli
  SOURCES test_tiler_cli.cpp
  LIBS duloc_map_tiles nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_map_tiles_cli PRIVATE DULOC_TILER_EXE="$<TARGET_FILE:duloc-tiler>")
add_dependencies(test_map_tiles_cli duloc-tiler)
