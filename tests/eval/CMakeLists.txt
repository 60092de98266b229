# Evaluator tests: library behaviour on trajectories with known errors, the duloc-eval program,
# a comparison with an independent implementation of evo's definitions, and the plot script.
duloc_add_test(test_eval
  SOURCES test_association.cpp test_metrics.cpp test_alignment.cpp test_availability.cpp
  LIBS duloc_eval
  LABELS unit)

duloc_add_test(test_eval_cli SOURCES test_eval_cli.cpp
               LIBS duloc_trajectory_io duloc_process nlohmann_json::nlohmann_json
               LABELS process)
target_include_directories(test_eval_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_eval_cli PRIVATE DULOC_EVAL_BIN="$<TARGET_FILE:duloc-eval>")
add_dependencies(test_eval_cli duloc-eval)

# The Python checks need numpy and matplotlib: use the first interpreter that has them, Debian's
# /usr/bin/python3 ahead of whatever python3 is first on PATH (e.g. a pyenv shim without them).
find_program(DULOC_EVAL_PYTHON_ON_PATH python3)
set(duloc_eval_python "")
foreach(candidate /usr/bin/python3 ${DULOC_EVAL_PYTHON_ON_PATH})
  if(NOT duloc_eval_python AND EXISTS "${candidate}")
    execute_process(COMMAND "${candidate}" -c "import numpy, matplotlib"
                    RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
    if(numpy_missing EQUAL 0)
      set(duloc_eval_python "${candidate}")
    endif()
  endif()
endforeach()
if(NOT duloc_eval_python)
  # Keep the tests so that they fail with the import error instead of silently not running.
  message(WARNING "no python3 with numpy and matplotlib found; the eval Python tests will fail")
  set(duloc_eval_python python3)
endif()

add_test(NAME eval_matches_evo_reference
         COMMAND ${duloc_eval_python} ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_evo_reference.py
                 --duloc-eval $<TARGET_FILE:duloc-eval>)
add_test(NAME plot_trajectory_writes_png
         COMMAND ${duloc_eval_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_trajectory.py
                 --script ${PROJECT_SOURCE_DIR}/tools/plot/plot_trajectory.py)
set_tests_properties(eval_matches_evo_reference plot_trajectory_writes_png PROPERTIES TIMEOUT 300
                     LABELS process)
