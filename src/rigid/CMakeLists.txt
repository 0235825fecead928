sisph_module(rigid SOURCES shape.cpp body.cpp angle.cpp state_load.cpp DEPENDS sisph::core)
