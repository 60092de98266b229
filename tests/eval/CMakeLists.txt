# Evaluator tests: library behaviour on trajectories with known errors, the duloc-eval program,
# a comparison with an independent implementation of evo's definitions, and the plot script.
duloc_add_test(test_eval
  SOURCES test_association.cpp test_metrics.cpp test_alignment.cpp test_availability.cpp
  LIBS duloc_eval)

duloc_add_test(test_eval_cli SOURCES test_eval_cli.cpp
               LIBS duloc_trajectory_io nlohmann_json::nlohmann_json)
target_include_directories(test_eval_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_eval_cli PRIVATE DULOC_EVAL_BIN="$<TARGET_FILE:duloc-eval>")
add_dependencies(test_eval_cli duloc-eval)
