# duloc_config: the files a user writes (vehicle.yaml: calibration; estimator.yaml: every
# estimator setting), read and validated at the edge, and the calibration applied to the estimator.
add_library(duloc_config
  src/apply_calibration.cpp
  src/config_files.cpp
  src/estimator_config.cpp
  src/transform_yaml.cpp
  src/vehicle_config.cpp
  src/yaml_map.cpp
  src/yaml_text.cpp)
target_include_directories(duloc_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_config PUBLIC duloc_common duloc_core PRIVATE duloc_files yaml-cpp fmt::fmt)
duloc_target_defaults(duloc_config)
