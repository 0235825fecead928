#pragma once
// Field-by-field comparison of scenes and the round trip through scene_to_yaml, for the loader's
// tests.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/error.hpp"

namespace sisph {

/// Field-by-field equality (Scene has no operator==), exact for doubles: the round trip promises
/// bit-identical values.
inline void expect_same(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source_file, b.source_file);
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.domain.lo, b.domain.lo);
  EXPECT_EQ(a.domain.hi, b.domain.hi);
  EXPECT_EQ(a.domain.periodic, b.domain.periodic);
  EXPECT_EQ(a.domain.imbalance_tolerance, b.domain.imbalance_tolerance);
  EXPECT_EQ(a.domain.outflow, b.domain.outflow);
  EXPECT_EQ(a.fluid.density, b.fluid.density);
  EXPECT_EQ(a.fluid.viscosity, b.fluid.viscosity);
  EXPECT_EQ(a.fluid.gravity, b.fluid.gravity);
  EXPECT_EQ(a.fluid.turbulence, b.fluid.turbulence);
  EXPECT_EQ(a.fluid.smagorinsky_coefficient, b.fluid.smagorinsky_coefficient);
  EXPECT_EQ(a.particles.spacing, b.particles.spacing);
  EXPECT_EQ(a.particles.h_factor, b.particles.h_factor);
  EXPECT_EQ(a.particles.kernel, b.particles.kernel);
  EXPECT_EQ(a.time.end, b.time.end);
  EXPECT_EQ(a.time.dt, b.time.dt);
  EXPECT_EQ(a.time.cfl, b.time.cfl);
  EXPECT_EQ(a.time.dt_max, b.time.dt_max);
  EXPECT_EQ(a.time.dt_min, b.time.dt_min);
  EXPECT_EQ(a.pressure.alpha, b.pressure.alpha);
  EXPECT_EQ(a.pressure.free_surface_threshold, b.pressure.free_surface_threshold);
  EXPECT_EQ(a.pressure.free_surface_divergence, b.pressure.free_surface_divergence);
  EXPECT_EQ(a.pressure.no_tension, b.pressure.no_tension);
  EXPECT_EQ(a.pressure.gradient_correction, b.pressure.gradient_correction);
  EXPECT_EQ(a.pressure.solver.rtol, b.pressure.solver.rtol);
  EXPECT_EQ(a.pressure.solver.atol, b.pressure.solver.atol);
  EXPECT_EQ(a.pressure.solver.max_iterations, b.pressure.solver.max_iterations);
  EXPECT_EQ(a.pressure.solver.ksp_type, b.pressure.solver.ksp_type);
  EXPECT_EQ(a.pressure.solver.pc_type, b.pressure.solver.pc_type);
  EXPECT_EQ(a.pressure.solver.amg_reuse_steps, b.pressure.solver.amg_reuse_steps);
  EXPECT_EQ(a.pressure.solver.smoother, b.pressure.solver.smoother);
  EXPECT_EQ(a.shifting.enabled, b.shifting.enabled);
  EXPECT_EQ(a.shifting.scaling, b.shifting.scaling);
  EXPECT_EQ(a.shifting.coefficient, b.shifting.coefficient);
  EXPECT_EQ(a.output.interval, b.output.interval);
  EXPECT_EQ(a.output.particles, b.output.particles);
  EXPECT_EQ(a.output.progress_interval, b.output.progress_interval);
  ASSERT_EQ(a.fluid_blocks.size(), b.fluid_blocks.size());
  for (std::size_t i = 0; i < a.fluid_blocks.size(); ++i) {
    EXPECT_EQ(a.fluid_blocks[i].min, b.fluid_blocks[i].min) << "fluid block " << i;
    EXPECT_EQ(a.fluid_blocks[i].max, b.fluid_blocks[i].max) << "fluid block " << i;
    EXPECT_EQ(a.fluid_blocks[i].velocity, b.fluid_blocks[i].velocity) << "fluid block " << i;
  }
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    EXPECT_EQ(a.walls[i].type, b.walls[i].type) << "wall " << i;
    EXPECT_EQ(a.walls[i].min, b.walls[i].min) << "wall " << i;
    EXPECT_EQ(a.walls[i].max, b.walls[i].max) << "wall " << i;
    EXPECT_EQ(a.walls[i].layers, b.walls[i].layers) << "wall " << i;
    EXPECT_EQ(a.walls[i].open_top, b.walls[i].open_top) << "wall " << i;
    EXPECT_EQ(a.walls[i].slip, b.walls[i].slip) << "wall " << i;
    EXPECT_EQ(a.walls[i].centre, b.walls[i].centre) << "wall " << i;
    EXPECT_EQ(a.walls[i].radius, b.walls[i].radius) << "wall " << i;
    EXPECT_EQ(a.walls[i].cylinder_axis, b.walls[i].cylinder_axis) << "wall " << i;
    EXPECT_EQ(a.walls[i].extent, b.walls[i].extent) << "wall " << i;
    const auto &ma = a.walls[i].motion, &mb = b.walls[i].motion;
    EXPECT_EQ(ma.type, mb.type) << "wall " << i;
    EXPECT_EQ(ma.velocity, mb.velocity) << "wall " << i;
    EXPECT_EQ(ma.table, mb.table) << "wall " << i;
    EXPECT_EQ(ma.start, mb.start) << "wall " << i;
    EXPECT_EQ(ma.direction, mb.direction) << "wall " << i;
    EXPECT_EQ(ma.acceleration, mb.acceleration) << "wall " << i;
    EXPECT_EQ(a.walls[i].material, b.walls[i].material) << "wall " << i;
  }
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const auto &x = a.bodies[i], &y = b.bodies[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.size, y.size);
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.cylinder_axis, y.cylinder_axis);
    EXPECT_EQ(x.parts, y.parts);
    EXPECT_EQ(x.density, y.density);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.position, y.position);
    EXPECT_NEAR(x.angle, y.angle, 1e-15 * (1 + std::abs(x.angle)));
    EXPECT_EQ(x.axis, y.axis);
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.angular_velocity, y.angular_velocity);
    EXPECT_EQ(x.motion, y.motion);
    EXPECT_EQ(x.layers, y.layers);
    EXPECT_EQ(x.slip, y.slip);
    EXPECT_EQ(x.material, y.material);
  }
  EXPECT_EQ(a.boundary.interpolation, b.boundary.interpolation);
  EXPECT_EQ(a.boundary.repulsion, b.boundary.repulsion);
  EXPECT_EQ(a.coupling.tolerance, b.coupling.tolerance);
  EXPECT_EQ(a.coupling.max_iterations, b.coupling.max_iterations);
  const auto &ca = a.contact, &cb = b.contact;
  EXPECT_EQ(ca.enabled, cb.enabled);
  ASSERT_EQ(ca.materials.size(), cb.materials.size());
  for (std::size_t i = 0; i < ca.materials.size(); ++i) {
    EXPECT_EQ(ca.materials[i].name, cb.materials[i].name) << "material " << i;
    EXPECT_EQ(ca.materials[i].youngs_modulus, cb.materials[i].youngs_modulus) << "material " << i;
    EXPECT_EQ(ca.materials[i].poisson_ratio, cb.materials[i].poisson_ratio) << "material " << i;
  }
  ASSERT_EQ(ca.pairs.size(), cb.pairs.size());
  for (std::size_t i = 0; i < ca.pairs.size(); ++i) {
    EXPECT_EQ(ca.pairs[i].materials, cb.pairs[i].materials) << "pair " << i;
    EXPECT_EQ(ca.pairs[i].friction, cb.pairs[i].friction) << "pair " << i;
    EXPECT_EQ(ca.pairs[i].restitution, cb.pairs[i].restitution) << "pair " << i;
  }
  EXPECT_EQ(ca.default_material, cb.default_material);
  EXPECT_EQ(ca.friction, cb.friction);
  EXPECT_EQ(ca.restitution, cb.restitution);
  EXPECT_EQ(ca.probe_spacing, cb.probe_spacing);
  EXPECT_EQ(ca.edge_radius, cb.edge_radius);
  EXPECT_EQ(ca.substep_fraction, cb.substep_fraction);
  EXPECT_EQ(ca.penetration_limit, cb.penetration_limit);
  EXPECT_EQ(ca.gap_width, cb.gap_width);
  ASSERT_EQ(a.probes.size(), b.probes.size());
  for (std::size_t i = 0; i < a.probes.size(); ++i) {
    EXPECT_EQ(a.probes[i].name, b.probes[i].name) << "probe " << i;
    EXPECT_EQ(a.probes[i].type, b.probes[i].type) << "probe " << i;
    EXPECT_EQ(a.probes[i].at, b.probes[i].at) << "probe " << i;
    EXPECT_EQ(a.probes[i].origin, b.probes[i].origin) << "probe " << i;
    EXPECT_EQ(a.probes[i].x, b.probes[i].x) << "probe " << i;
    EXPECT_EQ(a.probes[i].component, b.probes[i].component) << "probe " << i;
  }
}

inline void expect_round_trip(const Scene& s) {
  const std::string text = scene_to_yaml(s);
  Scene back;
  try {
    back = parse_scene(text, s.source_file);
  } catch (const InputError& e) {
    FAIL() << "scene_to_yaml output does not parse: " << e.what() << "\n" << text;
  }
  expect_same(s, back);
  EXPECT_EQ(scene_to_yaml(back), text);
}

}  // namespace sisph
