sisph_module(rigid SOURCES shape.cpp body.cpp angle.cpp DEPENDS sisph::core)
