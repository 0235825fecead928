sisph_module(boundary DEPENDS sisph::sph sisph::scene)
