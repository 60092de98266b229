duloc_add_test(test_core SOURCES test_so3.cpp test_state.cpp LIBS duloc_core)
