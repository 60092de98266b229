# Helpers shared by every target of the project.

# duloc_target_defaults(<target>): C++17 and warnings as errors for our own code.
# Generated code (fastddsgen) and third-party headers do not go through here.
function(duloc_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wnon-virtual-dtor -Werror)
endfunction()

# duloc_add_library(<name> SOURCES <file>... [PUBLIC <lib>...] [PRIVATE <lib>...]): a library in
# the folder layout of the adapters: its interface in include/, private headers beside the sources
# in src/, the links given, the defaults above.
function(duloc_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  duloc_target_defaults(${name})
endfunction()

# duloc_fastddsgen(<target> IDL <file.idl>... [INCLUDE_DIR <dir>]): runs fastddsgen at
# build time and builds the generated type support into the static library <target>; its headers
# are included as <duloc/wire/gen/<name>.h>.
function(duloc_fastddsgen target)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "IDL" ${ARGN})
  find_program(FASTDDSGEN fastddsgen REQUIRED)
  set(include_root ${CMAKE_CURRENT_BINARY_DIR}/${target}_gen)
  set(out_dir ${include_root}/duloc/wire/gen)
  file(MAKE_DIRECTORY ${out_dir})
  set(sources)
  foreach(idl ${ARG_IDL})
    get_filename_component(name ${idl} NAME_WE)
    get_filename_component(idl_abs ${idl} ABSOLUTE)
    set(gen ${out_dir}/${name}.cxx ${out_dir}/${name}.h
            ${out_dir}/${name}PubSubTypes.cxx ${out_dir}/${name}PubSubTypes.h)
    set(include_flag)
    if(ARG_INCLUDE_DIR)
      set(include_flag -I ${ARG_INCLUDE_DIR})
    endif()
    add_custom_command(
      OUTPUT ${gen}
      COMMAND ${FASTDDSGEN} -replace -cs -typeros2 ${include_flag} -d ${out_dir} ${idl_abs}
      DEPENDS ${idl_abs}
      COMMENT "fastddsgen ${name}.idl"
      VERBATIM)
    list(APPEND sources ${gen})
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${include_root})
  target_link_libraries(${target} PUBLIC fastcdr fastrtps)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -w)
endfunction()

# duloc_add_benchmark(<name> SOURCES <file>... [LIBS <lib>...]): a Google Benchmark program (run by
# hand, never in CI), built when DULOC_BUILD_BENCHMARKS is on and the library is installed.
function(duloc_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT DULOC_BUILD_BENCHMARKS)
    return()
  endif()
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  duloc_target_defaults(${name})
endfunction()
