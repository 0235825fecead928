sisph_test(NAME test_ppe SOURCES test_ppe_solver.cpp LIBS sisph::ppe RANKS 1 2 4 LABELS mpi)
sisph_test(NAME test_pockets SOURCES test_pockets.cpp LIBS sisph::ppe LABELS unit)
