# duloc_eval: scoring an estimated trajectory against ground truth (association, alignment,
# per-pose errors, statistics, availability, JSON report), callable in process.
# duloc-eval: its command-line front end on TUM files.
add_library(duloc_eval
  src/association.cpp
  src/alignment.cpp
  src/pose_error.cpp
  src/metrics.cpp
  src/availability.cpp
  src/evaluation.cpp
  src/report.cpp)
target_include_directories(duloc_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duloc_eval PUBLIC duloc_common Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
duloc_target_defaults(duloc_eval)

add_executable(duloc-eval src/main.cpp)
target_link_libraries(duloc-eval PRIVATE duloc_eval duloc_trajectory_io CLI11::CLI11)
duloc_target_defaults(duloc-eval)
