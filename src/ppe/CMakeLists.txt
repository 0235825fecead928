sisph_module(ppe SOURCES ppe_solver.cpp DEPENDS sisph::boundary sisph::scene PRIVATE_DEPENDS PkgConfig::PETSC)
