# The configuration files: vehicle.yaml and estimator.yaml (read, write, every refusal), the
# calibration applied to the estimator, and duloc-agent / duloc-mapbuild refusing a bad file.
duloc_add_test(test_config
  SOURCES test_vehicle_config.cpp test_estimator_config.cpp test_apply_calibration.cpp test_config_processes.cpp
  LIBS duloc_config duloc_sim_app duloc_process
  LABELS process)
target_compile_definitions(test_config PRIVATE DULOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               DULOC_AGENT_BIN="$<TARGET_FILE:duloc-agent>"
                                               DULOC_MAPBUILD_BIN="$<TARGET_FILE:duloc-mapbuild>")
add_dependencies(test_config duloc-agent duloc-mapbuild)
