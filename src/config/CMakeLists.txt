# The YAML scene loader: src/config/scene_loader.cpp lists what each file holds. Its private
# headers stay here; the public ones are in include/sisph/config/.
sisph_module(config
  SOURCES scene_loader.cpp text.cpp keys.cpp reader.cpp read_sections.cpp read_geometry.cpp
          read_bodies.cpp read_contact.cpp overrides.cpp scene_writer.cpp
          restart_rules.cpp
  DEPENDS sisph::scene sisph::core PRIVATE_DEPENDS yaml-cpp)
