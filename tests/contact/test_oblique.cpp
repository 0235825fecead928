#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

#include "contact_fixture.hpp"

using namespace sisph;
using namespace sisph::contact;
using namespace sisph::contact::testing;

namespace {

/// (angle from the normal in degrees, tangential restitution) of the CSV, skipping '#' lines and
/// the header.
std::vector<std::array<double, 2>> read_kharaz() {
  const std::string path = std::string(SISPH_SHARED_VALIDATION) + "/kharaz_2001_oblique_impact.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::vector<std::array<double, 2>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("angle", 0) == 0) continue;
    std::istringstream s(line);
    std::array<double, 2> r{};
    char comma = 0;
    s >> r[0] >> comma >> r[1];
    rows.push_back(r);
  }
  return rows;
}

/// Kharaz, Gorham & Salman (2001), the CSV's header: an Al2O3 sphere, d = 5 mm, E = 380 GPa,
/// nu = 0.23, on an aluminium-alloy anvil, E = 70 GPa, nu = 0.25, at 3.9 m/s, mu = 0.092. Density
/// of alumina 3950 kg/m^3 (not in the CSV). The normal restitution is not in the CSV either: 0.98
/// is assumed (in gross sliding e_t = 1 - mu (1 + e) cot(angle), so 0.02 in e moves e_t by 0.004
/// at 30 degrees and less above).
double tangential_restitution(double angle_deg) {
  ContactParams p;
  p.materials = {Material{"alumina", 380e9, 0.23}, Material{"al_alloy", 70e9, 0.25}};
  p.pairs = {PairProperties{"alumina", "al_alloy", 0.092, 0.98}};
  p.body_material = {"alumina"};
  p.wall_material = {"al_alloy"};
  const double r = 2.5e-3, v = 3.9, a = angle_deg * std::numbers::pi / 180.0;
  WallShape<3> anvil;
  anvil.lo = Vec<3>(-1, -1, -1);
  anvil.hi = Vec<3>(1, 1, 0);
  std::vector<rigid::RigidBody<3>> bodies;
  bodies.emplace_back(rigid::SphereShape<3>{r}, rigid::Density{3950.0}, rigid::Dofs<3>::all_free());
  bodies[0].set_pose(Vec<3>(0, 0, r + 1e-7), Eigen::Quaterniond::Identity());
  const Vec<3> vin(v * std::sin(a), 0.0, -v * std::cos(a));
  bodies[0].set_velocity(vin, Vec<3>::Zero());
  ContactLoad<3> contact(p, {anvil}, bodies);
  Recorder<3> rec(contact);
  const std::vector<double> held(6, 0.0);
  run<3>(bodies, rec, held, 1e-5, 1e-3,
         [&](double) { return rec.last > 0.0 && contact.active_points(0) == 0; });
  EXPECT_GT(bodies[0].state().velocity[2], 0.0);  // rebounded
  return bodies[0].state().velocity[0] / vin[0];
}

}  // namespace

TEST(ContactOblique, TangentialRestitutionFollowsKharaz2001From30To60Degrees) {
  const auto rows = read_kharaz();
  ASSERT_EQ(rows.size(), 8U);
  int checked = 0;
  for (const auto& [angle, measured] : rows) {
    const double et = tangential_restitution(angle);
    std::cout << "angle " << angle << " deg: e_t = " << et << " (Kharaz 2001: " << measured
              << ")\n";
    if (angle >= 30.0 && angle <= 60.0) {
      EXPECT_NEAR(et, measured, 0.05) << "angle " << angle;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
  // The model curve for postprocess/plot_oblique_impact.py: angle_deg, et_model every degree from
  // 1 to 85, written only when SISPH_OBLIQUE_CSV names a file.
  const char* csv = std::getenv("SISPH_OBLIQUE_CSV");
  if (csv != nullptr && *csv != '\0') {
    std::ofstream out(csv);
    ASSERT_TRUE(out.good()) << "cannot write " << csv;
    out << "angle_deg,et_model\n";
    out.precision(10);
    for (int angle = 1; angle <= 85; ++angle)
      out << angle << "," << tangential_restitution(static_cast<double>(angle)) << "\n";
    std::cout << "model curve written to " << csv << "\n";
  }
}
