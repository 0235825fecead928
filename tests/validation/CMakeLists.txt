# Validation against closed-form solutions and published data (../shared/validation, copied where
# noted). Each test runs a shipped scene in-process with a few --set overrides.
sisph_test(NAME test_hydrostatic SOURCES test_hydrostatic.cpp LIBS sisph::config sisph::solver
           LABELS validation TIMEOUT 1200)
sisph_test(NAME test_dambreak SOURCES test_dambreak.cpp LIBS sisph::config sisph::solver
           LABELS validation TIMEOUT 1200)
sisph_test(NAME test_channel_flows SOURCES test_channel_flows.cpp
           LIBS sisph::config sisph::solver LABELS validation TIMEOUT 1200)
sisph_test(NAME test_wall_penetration SOURCES test_wall_penetration.cpp
           LIBS sisph::config sisph::solver RANKS 1 4 LABELS validation TIMEOUT 1200)
sisph_test(NAME test_dambreak_gate SOURCES test_dambreak_gate.cpp
           LIBS sisph::config sisph::solver LABELS validation TIMEOUT 1200)
