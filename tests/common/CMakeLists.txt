duloc_add_test(test_common SOURCES test_trajectory.cpp test_tum.cpp test_huge_page_allocator.cpp test_statistics.cpp
                                   test_atomic_file.cpp test_child_process.cpp test_dds_shm_cleanup.cpp
               LIBS duloc_common duloc_trajectory_io duloc_files duloc_process
               LABELS process)

if(TARGET duloc_sqlite)
  duloc_add_test(test_sqlite SOURCES test_sqlite.cpp LIBS duloc_sqlite LABELS unit)
endif()
