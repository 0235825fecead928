sisph_module(sph DEPENDS sisph::neighbours sisph::scene)
