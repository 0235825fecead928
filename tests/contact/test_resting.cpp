#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "contact_fixture.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

struct Rest {
  double drift;      ///< largest distance of the centre from where it was at 0.5 s
  double spin;       ///< largest |omega| after 0.5 s
  double spin_late;  ///< largest |omega| in the last 0.5 s
  double depth;      ///< largest penetration seen
  double substeps;   ///< sub-steps per fluid step, mean
};

/// The paper's PLA girder (2D: a deck 1.0 x 0.1 on two webs 0.1 x 0.2, density 1250) set down on
/// a fixed pier body (a box 1.2 x 0.4), run dry in fluid steps of 0.5 ms for 2.5 s.
Rest girder_on_pier(double spacing) {
  ContactParams p;
  p.materials = {Material{"pla", 5e9, 0.28}, Material{"concrete", 30e9, 0.2}};
  p.pairs = {PairProperties{"pla", "concrete", 0.05, 0.8}};
  p.body_material = {"pla", "concrete"};
  p.probe_spacing = spacing;
  std::vector<rigid::RigidBody<2>> bodies;
  const auto girder = rigid::make_box_union<2>({{Vec<2>(0.0, 0.25), Vec<2>(0.5, 0.05)},
                                                {Vec<2>(-0.35, 0.1), Vec<2>(0.05, 0.1)},
                                                {Vec<2>(0.35, 0.1), Vec<2>(0.05, 0.1)}});
  bodies.emplace_back(girder, rigid::Density{1250.0}, rigid::Dofs<2>::all_free());
  bodies.emplace_back(rigid::BoxShape<2>{Vec<2>(0.6, 0.2)}, rigid::Density{2400.0},
                      rigid::Dofs<2>::all_fixed());
  // The girder's feet at y = 0 (its shape frame), on the pier's top at y = 0.
  bodies[0].set_pose(bodies[0].com_offset(), 0.0);
  bodies[1].set_pose(Vec<2>(0.0, -0.2), 0.0);
  bodies[0].set_velocity(Vec<2>::Zero(), 0.02);  // a nudge: the rocking must die out, not grow
  ContactLoad<2> c(p, {}, bodies);
  const auto held = held_gravity<2>(bodies, Vec<2>(0.0, -9.81));
  Rest r{0.0, 0.0, 0.0, 0.0, 0.0};
  Vec<2> at = Vec<2>::Zero();
  double t = 0.0;
  long steps = 0, sub = 0;
  const double dt = 5e-4;
  while (t < 2.5 - 1e-9) {
    sub += rigid::advance_bodies<2>(std::span<rigid::RigidBody<2>>(bodies), held, &c, t, dt);
    c.commit();
    t += dt;
    ++steps;
    if (std::abs(t - 0.5) < 1e-9) at = bodies[0].state().position;
    if (t > 0.5) {
      r.drift = std::max(r.drift, (bodies[0].state().position - at).norm());
      r.spin = std::max(r.spin, std::abs(bodies[0].angular_velocity()));
    }
    if (t > 2.0) r.spin_late = std::max(r.spin_late, std::abs(bodies[0].angular_velocity()));
  }
  r.depth = c.max_penetration(0);
  r.substeps = static_cast<double>(sub) / static_cast<double>(steps);
  EXPECT_EQ(c.active_points(0), c.active_points(1));
  EXPECT_GT(c.active_points(0), 0);
  return r;
}

}  // namespace

TEST(ContactResting, GirderOnAFixedPierStaysPutAtTheFluidStep) {
  for (double spacing : {0.02, 0.01}) {
    const Rest r = girder_on_pier(spacing);
    std::cout << "probe spacing " << spacing << ": drift " << r.drift << " m, |omega| " << r.spin
              << " then " << r.spin_late << " 1/s, penetration " << r.depth << " m, " << r.substeps
              << " sub-steps per 0.5 ms step\n";
    EXPECT_LT(r.drift, 1e-6);
    EXPECT_LT(r.spin_late, 1e-6);  // from 0.02 1/s at the start
    EXPECT_LE(r.spin_late, r.spin);
    // 90 um including the settling from first touch: 0.9 % of d0 = 1 cm (2D: the point law per
    // unit depth, softer than a line contact).
    EXPECT_LT(r.depth, 1e-4);
  }
}
