# Dry contact: Hertz impact, friction on an incline, oblique impact against Kharaz et al. (2001)
# (read from ../shared/validation at run time), energy over random collisions.
sisph_test(NAME test_contact SOURCES test_hertz.cpp test_geometry.cpp test_friction.cpp test_oblique.cpp test_energy.cpp test_history.cpp test_resting.cpp LIBS sisph::contact LABELS unit TIMEOUT 120)
target_compile_definitions(test_contact
                           PRIVATE SISPH_SHARED_VALIDATION="${CMAKE_SOURCE_DIR}/../shared/validation")
