sisph_test(NAME test_boundary SOURCES test_wall_geometry.cpp LIBS sisph::boundary LABELS unit)
