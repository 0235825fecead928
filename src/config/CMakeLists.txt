sisph_module(config SOURCES scene_loader.cpp DEPENDS sisph::scene sisph::core PRIVATE_DEPENDS yaml-cpp)
