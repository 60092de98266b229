# End-to-end localization on a simulated drive with known ground truth (the programs as processes).
find_program(DULOC_AGENT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DULOC_AGENT_PYTHON)
  find_program(DULOC_AGENT_PYTHON python3 REQUIRED)
endif()
add_test(NAME localization_e2e_yard
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_yard.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${DULOC_AGENT_PYTHON})
set_tests_properties(localization_e2e_yard PROPERTIES TIMEOUT 900 LABELS e2e)
add_test(NAME localization_e2e_yard_real
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_yard_real.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${DULOC_AGENT_PYTHON})
set_tests_properties(localization_e2e_yard_real PROPERTIES TIMEOUT 900 LABELS e2e)

duloc_add_test(test_agent SOURCES test_estimator_input.cpp test_head_fusion.cpp test_fusing_bag_source.cpp
               test_localization_health.cpp test_health_csv.cpp test_prior_map_tiles.cpp
               LIBS duloc_agent_runtime duloc_agent_app duloc_sim_app)

# The agent on the fleet topics: map check, health classifier and accumulator, source specs.
duloc_add_test(test_agent_dds SOURCES test_map_check.cpp test_health_classifier.cpp
               test_health_accumulator.cpp test_source_spec.cpp test_vehicle_reporter.cpp
               test_paced_source.cpp
               LIBS duloc_agent_fleet)
