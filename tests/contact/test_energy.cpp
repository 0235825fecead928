#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <variant>

#include "contact_fixture.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

Eigen::Quaterniond random_rotation(Rng& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Vec<3> random_vector(Rng& rng, double scale) {
  return Vec<3>(uniform(rng, -scale, scale), uniform(rng, -scale, scale),
                uniform(rng, -scale, scale));
}

/// Lowest (dir = -1) or highest (dir = +1) reach of a body along z from its centre (of the
/// bounding box's corners for a cylinder: then it starts a little further off).
double extent_z(const rigid::RigidBody<3>& b, double dir) {
  if (const auto* s = std::get_if<rigid::SphereShape<3>>(&b.shape())) return dir * s->radius;
  const auto [lo, hi] = rigid::bounds<3>(b.shape());
  double best = -dir * 1e300;
  for (int c = 0; c < 8; ++c) {
    const Vec<3> corner((c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]);
    const double z = (b.rotation() * corner)[2];
    best = dir > 0 ? std::max(best, z) : std::min(best, z);
  }
  return best;
}

/// The smallest half extent (a sphere's radius).
template <int D>
double bounds_radius(const rigid::RigidBody<D>& b) {
  const auto box = rigid::bounds<D>(b.shape());
  return box[1].minCoeff();
}

/// Lowest reach of a 2D body along y from its centre.
double lowest_2d(const rigid::RigidBody<2>& b) {
  if (const auto* s = std::get_if<rigid::SphereShape<2>>(&b.shape())) return -s->radius;
  const auto [lo, hi] = rigid::bounds<2>(b.shape());
  double best = 1e300;
  for (int c = 0; c < 4; ++c)
    best = std::min(best,
                    (b.rotation() * Vec<2>((c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1]))[1]);
  return best;
}

struct Outcome {
  double before, after;
  bool touched;
};

/// Runs a dry collision to its end (no contact point active for 20 ms after the first contact)
/// and returns the energy before and after (kinetic plus what the springs still hold).
template <int D>
Outcome collide(std::vector<rigid::RigidBody<D>>& bodies, std::vector<WallShape<D>> walls,
                const ContactParams& p) {
  ContactLoad<D> contact(p, std::move(walls), bodies);
  const std::vector<double> held(bodies.size() * rigid::StateLoad<D>::nq, 0.0);
  auto kinetic = [&] {
    double e = 0.0;
    for (const auto& b : bodies) e += b.kinetic_energy();
    return e;
  };
  const double before = kinetic();
  bool touched = false;
  double quiet = 0.0;
  run<D>(bodies, contact, held, 1e-3, 0.5, [&](double) {
    int active = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) active += contact.active_points(b);
    touched = touched || active > 0;
    quiet = active > 0 ? 0.0 : quiet + 1e-3;
    return touched && quiet > 0.02;
  });
  return Outcome{before, kinetic() + contact.stored_energy(), touched};
}

ContactParams random_params(Rng& rng, int bodies, int walls) {
  ContactParams p;
  p.materials = {Material{"a", 1e7, 0.3}, Material{"b", 3e7, 0.45}};
  // Restitution from a few values (each is calibrated once), friction anywhere in [0, 0.8].
  const std::array<double, 5> es{0.5, 0.8, 0.9, 0.95, 0.99};
  auto e = [&] { return es[static_cast<std::size_t>(uniform(rng, 0.0, 5.0))]; };
  p.pairs = {PairProperties{"a", "b", uniform(rng, 0.0, 0.8), e()},
             PairProperties{"a", "a", uniform(rng, 0.0, 0.8), e()},
             PairProperties{"b", "b", uniform(rng, 0.0, 0.8), e()}};
  for (int i = 0; i < bodies; ++i) p.body_material.push_back(uniform(rng, 0, 1) < 0.5 ? "a" : "b");
  for (int i = 0; i < walls; ++i) p.wall_material.push_back("b");
  p.probe_spacing = 0.06;
  return p;
}

/// A 3D sphere or box thrown at a floor, at a sphere or at a box, at random angles and spins.
Outcome random_3d(Rng& rng) {
  // 0-1: sphere, box on the floor; 2-4: pairs; 5: a cylinder on the floor.
  const int kind = static_cast<int>(uniform(rng, 0.0, 6.0));
  auto make = [&](bool sphere) {
    return sphere ? rigid::RigidBody<3>(rigid::SphereShape<3>{uniform(rng, 0.03, 0.1)},
                                        rigid::Density{uniform(rng, 500, 3000)},
                                        rigid::Dofs<3>::all_free())
                  : rigid::RigidBody<3>(
                        rigid::BoxShape<3>{Vec<3>(uniform(rng, 0.03, 0.1), uniform(rng, 0.03, 0.1),
                                                  uniform(rng, 0.03, 0.1))},
                        rigid::Density{uniform(rng, 500, 3000)}, rigid::Dofs<3>::all_free());
  };
  std::vector<rigid::RigidBody<3>> bodies;
  std::vector<WallShape<3>> walls;
  const double gap = 1e-4, speed = uniform(rng, 0.1, 2.0);
  // From the normal: up to 86 degrees on the floor, 57 between bodies (which then still meet).
  const double angle = uniform(rng, 0.0, kind <= 1 || kind == 5 ? 1.5 : 1.0);
  const double azimuth = uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const Vec<3> v(speed * std::sin(angle) * std::cos(azimuth),
                 speed * std::sin(angle) * std::sin(azimuth), -speed * std::cos(angle));
  if (kind <= 1 || kind == 5) {
    if (kind == 5) {
      bodies.emplace_back(rigid::CylinderShape<3>{uniform(rng, 0.03, 0.1), uniform(rng, 0.05, 0.3),
                                                  static_cast<int>(uniform(rng, 0.0, 3.0))},
                          rigid::Density{uniform(rng, 500, 3000)}, rigid::Dofs<3>::all_free());
    } else {
      bodies.push_back(make(kind == 0));
    }
    WallShape<3> floor;
    floor.lo = Vec<3>(-10, -10, -1);
    floor.hi = Vec<3>(10, 10, 0);
    walls.push_back(floor);
    bodies[0].set_pose(Vec<3>::Zero(), random_rotation(rng));
    bodies[0].set_pose(Vec<3>(0, 0, gap - extent_z(bodies[0], -1.0)),
                       bodies[0].state().orientation);
    bodies[0].set_velocity(v, random_vector(rng, 20.0));
  } else {
    // kind 2: sphere on sphere, 3: box on sphere, 4: box on box; the lower body is free too.
    bodies.push_back(make(kind != 4));
    bodies.push_back(make(kind == 2));
    for (auto& b : bodies) b.set_pose(Vec<3>::Zero(), random_rotation(rng));
    const double lateral = 0.3 * std::min(bounds_radius(bodies[0]), bounds_radius(bodies[1]));
    const Vec<3> at(uniform(rng, -lateral, lateral), uniform(rng, -lateral, lateral),
                    extent_z(bodies[0], 1.0) - extent_z(bodies[1], -1.0) + gap);
    bodies[1].set_pose(at, bodies[1].state().orientation);
    bodies[0].set_velocity(random_vector(rng, 0.2), random_vector(rng, 10.0));
    bodies[1].set_velocity(v, random_vector(rng, 10.0));
  }
  const auto p =
      random_params(rng, static_cast<int>(bodies.size()), static_cast<int>(walls.size()));
  return collide<3>(bodies, walls, p);
}

/// A 2D disc or box thrown at a box wall, a tank's floor or a cylinder wall.
Outcome random_2d(Rng& rng) {
  const bool disc = uniform(rng, 0.0, 1.0) < 0.5;
  const int wall = static_cast<int>(uniform(rng, 0.0, 3.0));
  std::vector<rigid::RigidBody<2>> bodies;
  if (disc) {
    bodies.emplace_back(rigid::SphereShape<2>{uniform(rng, 0.03, 0.1)},
                        rigid::Density{uniform(rng, 500, 3000)}, rigid::Dofs<2>::all_free());
  } else {
    bodies.emplace_back(
        rigid::BoxShape<2>{Vec<2>(uniform(rng, 0.03, 0.1), uniform(rng, 0.03, 0.1))},
        rigid::Density{uniform(rng, 500, 3000)}, rigid::Dofs<2>::all_free());
  }
  WallShape<2> w;
  double top = 0.0;  // the wall's surface under the body, at x = 0
  if (wall == 0) {
    w.lo = Vec<2>(-10, -1);
    w.hi = Vec<2>(10, 0);
  } else if (wall == 1) {
    w.type = WallShape<2>::Type::Tank;
    w.lo = Vec<2>(-10, 0);
    w.hi = Vec<2>(10, 2);
    w.thickness = 0.2;
  } else {
    w.type = WallShape<2>::Type::Cylinder;
    w.radius = uniform(rng, 0.05, 0.5);
    w.centre = Vec<2>(0.0, -w.radius);
  }
  bodies[0].set_pose(Vec<2>::Zero(), uniform(rng, 0.0, 6.3));
  bodies[0].set_pose(Vec<2>(uniform(rng, -0.02, 0.02), top + 1e-4 - lowest_2d(bodies[0])),
                     bodies[0].state().orientation);
  const double speed = uniform(rng, 0.1, 2.0), angle = uniform(rng, -1.5, 1.5);
  bodies[0].set_velocity(Vec<2>(speed * std::sin(angle), -speed * std::cos(angle)),
                         uniform(rng, -20.0, 20.0));
  const auto p = random_params(rng, 1, 1);
  return collide<2>(bodies, {w}, p);
}

}  // namespace

TEST(ContactEnergy, NoRandomDryCollisionEndsWithMoreEnergyThanItBegan) {
  Rng rng(20261218);
  int touched = 0, n = 0;
  double worst = 0.0, lost = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const Outcome o = i % 10 < 7 ? random_3d(rng) : random_2d(rng);
    ++n;
    touched += o.touched ? 1 : 0;
    const double gain = (o.after - o.before) / o.before;
    worst = std::max(worst, gain);
    lost += -gain;
    EXPECT_LE(gain, 1e-9) << "collision " << i;
  }
  std::cout << n << " collisions, " << touched << " with contact; largest relative change " << worst
            << ", mean loss " << lost / n << "\n";
  EXPECT_GE(touched, 950);
}
