# GoogleTest suites, one executable per module; ctest runs them all.

# duloc_add_test(<name> SOURCES <files>... LIBS <targets>...)
function(duloc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  duloc_target_defaults(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(common)
add_subdirectory(core)
add_subdirectory(bag)
add_subdirectory(eval)
add_subdirectory(sim/world)
add_subdirectory(sim/motion)
add_subdirectory(sim/app)
add_subdirectory(map_tiles)
