sisph_test(NAME test_rigid SOURCES test_shapes.cpp test_dynamics.cpp LIBS sisph::rigid LABELS unit)
