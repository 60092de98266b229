# libFuzzer targets of the tile decoder and the manifest parser. The project builds with g++,
# which has no -fsanitize=fuzzer, so when a clang++ that links libFuzzer is found the fuzzers are
# compiled by a custom command from the library's decoding sources (no CGAL, no plane fit).
# Without such a compiler nothing is built and the fuzz ctests are skipped (package: clang and
# libclang-rt-dev on Debian 12).

# The seed corpus generator uses the normal build.
add_executable(make_seed_corpus make_seed_corpus.cpp)
target_link_libraries(make_seed_corpus PRIVATE duloc_map_tiles)
duloc_target_defaults(make_seed_corpus)

find_program(DULOC_FUZZ_CXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT DULOC_FUZZ_CXX)
  message(STATUS "map_tiles fuzzers: no clang++ found, not built")
  return()
endif()
set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
execute_process(COMMAND ${DULOC_FUZZ_CXX} -fsanitize=fuzzer ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "map_tiles fuzzers: ${DULOC_FUZZ_CXX} cannot link -fsanitize=fuzzer, not built")
  return()
endif()
message(STATUS "map_tiles fuzzers: built with ${DULOC_FUZZ_CXX}")

set(src ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(decoder_sources ${src}/payload_codec.cpp ${src}/sha256.cpp ${src}/tile_codec.cpp
    ${src}/tile_error.cpp ${src}/tile_header_codec.cpp ${src}/tile_id.cpp)
set(core_include ${PROJECT_SOURCE_DIR}/core/include)  # the voxel key (header only)
file(GLOB fuzz_headers ${CMAKE_CURRENT_SOURCE_DIR}/../include/duloc/map_tiles/*.hpp ${src}/*.hpp
     ${core_include}/duloc/core/voxel_key.hpp)
set(fuzz_flags -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -Wall -Wextra -DFMT_SHARED
    -I${CMAKE_CURRENT_SOURCE_DIR}/../include -I${src} -I${PROJECT_SOURCE_DIR}/common/include
    -I${core_include} -isystem ${EIGEN3_INCLUDE_DIR})

# duloc_fuzzer(<name> <main source> <library sources>...)
function(duloc_fuzzer name main)
  set(out ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${DULOC_FUZZ_CXX} ${fuzz_flags} ${CMAKE_CURRENT_SOURCE_DIR}/${main} ${ARGN}
            -o ${out} -lzstd -lcrypto -lfmt
    DEPENDS ${main} ${ARGN} ${fuzz_headers}
    COMMENT "clang++ -fsanitize=fuzzer ${name}"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${out})
  set_target_properties(${name} PROPERTIES DULOC_EXECUTABLE ${out})
endfunction()

duloc_fuzzer(fuzz_tile_decoder fuzz_tile_decoder.cpp ${decoder_sources})
duloc_fuzzer(fuzz_manifest fuzz_manifest.cpp ${decoder_sources} ${src}/manifest.cpp)
