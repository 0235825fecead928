# The scene loader: valid scenes (docs example, inputs/, round trips, defaults, --set) and a corpus
# of malformed scenes in malformed/, each naming the message it must produce.
sisph_test(test_config SOURCES test_scene_loader.cpp test_scene_contact.cpp
                   test_malformed_scenes.cpp test_restart_rules.cpp
           LIBS sisph::config LABELS unit)
# docs/scene-reference.md against the loader's key table (found through SISPH_SOURCE_DIR, which
# sisph_test defines from CMAKE_SOURCE_DIR at configure time).
sisph_test(test_scene_reference SOURCES test_scene_reference.cpp LIBS sisph::config LABELS unit)
