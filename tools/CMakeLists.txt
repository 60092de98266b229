# Programs around the core: the simulator (DULOC_BUILD_SIM); the evaluator, bag tool, map builder
# and fleet replay (DULOC_BUILD_TOOLS).
if(DULOC_BUILD_SIM)
  add_subdirectory(sim)
endif()
if(DULOC_BUILD_TOOLS)
  add_subdirectory(eval)
  add_subdirectory(bag)
  add_subdirectory(mapbuild)
  add_subdirectory(replay)
endif()
