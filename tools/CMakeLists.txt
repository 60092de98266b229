# Programs around the core: simulator, evaluator, bag inspection.
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(bag)
add_subdirectory(mapbuild)
add_subdirectory(fleet)
