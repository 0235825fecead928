# The scene as plain data (what a scene file says, resolved) and the plain parameter types it holds:
# domain, PPE, kernel choice, marker interpolation, wall motion. No solver code: config builds a
# Scene from YAML without linking the solver, and the modules that use these types link this one.
sisph_module(scene DEPENDS sisph::core)
