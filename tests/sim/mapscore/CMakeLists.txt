# Tests of duloc-mapscore's measure (duloc_sim_mapscore) on a generated yard.
duloc_add_test(test_sim_mapscore SOURCES test_map_score.cpp LIBS duloc_sim_mapscore LABELS unit)
