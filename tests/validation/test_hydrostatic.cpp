// Hydrostatic tank in 2D and 3D (docs/validation.md): after the settling time
// - the time-averaged pressure at probes from the bottom to near the surface is within 2 % of
//   rho g H of rho g (H_s - z), H_s the measured free surface (height probe); in the coarse runs
//   (20 particles deep) of rho g (H_p - z), H_p below (see there);
// - the time-averaged pressure of the wall particles next to the fluid (bottom, and side walls
//   between 0.1 H and 0.9 H) is within 1 % of rho g H of rho g (H_s - z) in the 80-deep 2D tank,
//   of rho g (H_p - z) in the others, H_p the mean height of the free-surface particles (where the
//   method puts p = 0), and H_s - H_p is half a spacing;
// - the fluid is at rest (speed RMS < 0.5 %, max < 3 % of sqrt(g H) at every step of the
//   averaging window) and no fluid particle is ever inside a wall or outside the domain.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/solver/simulation.hpp"

using namespace sisph;

namespace {

/// Which surface the checks hold the pressures to: the height probe's H_s or the free-surface
/// particles' H_p (half a spacing lower).
enum class Reference { Surface, Particles };

/// Runs a shipped scene to t_end with the overrides and checks the still water from t_settle on:
/// the probes against `probes`, the wall layers against `walls`.
template <int D>
void run_hydrostatic(const std::string& file, double t_end, double t_settle, Reference probes,
                     Reference walls, std::vector<std::string> overrides = {}) {
  overrides.push_back("time.end=" + std::to_string(t_end));
  Scene scene = load_scene(std::string(SISPH_SOURCE_DIR) + "/inputs/" + file, overrides);
  const double H = scene.fluid_blocks[0].max[D - 1] - scene.fluid_blocks[0].min[D - 1];
  const double g = std::abs(scene.fluid.gravity[D - 1]);
  const double rho = scene.fluid.density;
  const double c = std::sqrt(g * H);
  RunOptions opts;
  opts.progress = false;
  Simulation<D> sim(MPI_COMM_WORLD, scene, opts);
  const std::int64_t fluid0 = sim.counts().fluid;
  const std::size_t np = scene.probes.size();
  std::vector<double> sum(np, 0.0);
  int samples = 0;
  const double d0 = scene.particles.spacing;
  const auto& lo = scene.walls[0].min;
  const auto& hi = scene.walls[0].max;
  // Is x within the middle 80 % of the tank along every horizontal axis?
  auto central = [&](const Vec<D>& x) {
    for (int a = 0; a < D - 1; ++a) {
      const double w = hi[a] - lo[a];
      if (x[a] < lo[a] + 0.1 * w || x[a] > hi[a] - 0.1 * w) return false;
    }
    return true;
  };
  // Horizontal position of a wall particle: 0 over the floor, 1 in the first layer of a side wall
  // (one horizontal coordinate half a spacing outside the tank, the others inside), -1 otherwise.
  auto wall_place = [&](const Vec<D>& x) {
    int outside = 0, first_layer = 0;
    for (int a = 0; a < D - 1; ++a) {
      if (x[a] > lo[a] && x[a] < hi[a]) continue;
      ++outside;
      if (std::abs(x[a] - (lo[a] - 0.5 * d0)) < 1e-6 || std::abs(x[a] - (hi[a] + 0.5 * d0)) < 1e-6)
        ++first_layer;
    }
    return outside == 0 ? 0 : (outside == 1 && first_layer == 1 ? 1 : -1);
  };
  // Wall particles of the first layer: the mean of p_w + rho g z_w at a step, summed over steps
  // (its time average less rho g H_ref is the mean deviation from rho g (H_ref - z_w)).
  std::array<double, 2> wall_sum{0.0, 0.0};  // bottom, side
  double hp_sum = 0.0, rms_max = 0.0, speed_max = 0.0;
  bool has_sides = false;
  const auto start = std::chrono::steady_clock::now();
  while (sim.time() < t_end - 1e-9) {
    sim.step();
    if (sim.time() < t_settle) continue;
    const auto v = sim.probe_values();
    for (std::size_t k = 0; k < np; ++k) sum[k] += v[k];
    ++samples;
    const auto& p = sim.particles();
    const auto& fs = sim.free_surface();
    double zs = 0.0, ns = 0.0, s2 = 0.0, smax = 0.0, nf = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Fluid) continue;
      s2 += p.v[i].squaredNorm();
      smax = std::max(smax, p.v[i].norm());
      nf += 1;
      if (fs[i] && central(p.x[i])) {
        zs += p.x[i][D - 1];
        ns += 1;
      }
    }
    rms_max =
        std::max(rms_max, std::sqrt(all_sum(MPI_COMM_WORLD, s2) / all_sum(MPI_COMM_WORLD, nf)));
    speed_max = std::max(speed_max, all_max(MPI_COMM_WORLD, smax));
    const double hp = all_sum(MPI_COMM_WORLD, zs) / all_sum(MPI_COMM_WORLD, ns);
    hp_sum += hp;
    double dev_bottom = 0.0, n_bottom = 0.0, dev_side = 0.0, n_side = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.kind[i] != Kind::Wall) continue;
      const double z = p.x[i][D - 1];
      const double dev = p.p[i] + rho * g * z;
      const int place = wall_place(p.x[i]);
      if (std::abs(z + 0.5 * d0) < 1e-6 && place == 0) {
        dev_bottom += dev;
        n_bottom += 1;
      } else if (place == 1 && z > 0.1 * H && z < 0.9 * H) {
        dev_side += dev;
        n_side += 1;
      }
    }
    wall_sum[0] += all_sum(MPI_COMM_WORLD, dev_bottom) / all_sum(MPI_COMM_WORLD, n_bottom);
    // A layer periodic along the horizontal axes has no side walls.
    const double sides = all_sum(MPI_COMM_WORLD, n_side);
    has_sides = sides > 0.0;
    if (has_sides) wall_sum[1] += all_sum(MPI_COMM_WORLD, dev_side) / sides;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_GT(samples, 10);
  double hs = 0.0;
  for (std::size_t k = 0; k < np; ++k)
    if (scene.probes[k].type == ProbeSpec::Type::Height) hs = sum[k] / samples;
  EXPECT_NEAR(hs, H, 0.05 * H) << "free surface drifted";
  const double hp = hp_sum / samples;
  // Mean deviation of the wall layers from rho g (H_ref - z), H_ref the surface or the particles.
  auto wall_dev = [&](int k, Reference r) {
    return wall_sum[k] / samples - rho * g * (r == Reference::Surface ? hs : hp);
  };
  auto side = [&](Reference r) {
    return has_sides ? wall_dev(1, r) : std::numeric_limits<double>::quiet_NaN();
  };
  const ParticleCounts counts = sim.counts();  // collective: outside the rank-0 block
  if (comm_rank(MPI_COMM_WORLD) == 0) {
    std::printf(
        "H_s %.4f m, free-surface particles at %.4f m; wall pressure - rho g (H_p - z): "
        "bottom %.2f Pa, side %.2f Pa; - rho g (H_s - z): bottom %.2f Pa, side %.2f Pa (1 %% "
        "of rho g H = %.1f Pa; no side walls: nan); speed RMS at most %.3g %%, max %.3g %% of "
        "sqrt(g H)\n",
        hs, hp, wall_dev(0, Reference::Particles), side(Reference::Particles),
        wall_dev(0, Reference::Surface), side(Reference::Surface), 0.01 * rho * g * H,
        100.0 * rms_max / c, 100.0 * speed_max / c);
    std::printf(
        "  %ld steps of %g s in %.1f s (%.1f ms a step), %ld fluid and %ld wall particles, "
        "%d samples from t = %.3f s\n",
        sim.steps(), sim.last_dt(), wall_s, 1e3 * wall_s / static_cast<double>(sim.steps()),
        static_cast<long>(counts.fluid), static_cast<long>(counts.wall), samples, t_settle);
    for (std::size_t k = 0; k < np; ++k)
      if (scene.probes[k].type == ProbeSpec::Type::Pressure)
        std::printf("  %s: %.1f Pa, rho g (H_s - z) = %.1f Pa, rho g (H_p - z) = %.1f Pa\n",
                    scene.probes[k].name.c_str(), sum[k] / samples,
                    rho * g * (hs - scene.probes[k].at[D - 1]),
                    rho * g * (hp - scene.probes[k].at[D - 1]));
  }
  const char* wall_ref = walls == Reference::Surface ? " against H_s" : " against H_p";
  EXPECT_LT(std::abs(wall_dev(0, walls)), 0.01 * rho * g * H) << "bottom wall pressure" << wall_ref;
  if (has_sides) {
    EXPECT_LT(std::abs(wall_dev(1, walls)), 0.01 * rho * g * H) << "side wall pressure" << wall_ref;
  }
  // The method puts p = 0 at the free-surface particles, half a spacing below the surface the
  // height probe reports: the probes are that much (rho g d0 / 2) below rho g (H_s - z), 1.2 % of
  // rho g H at d0 = 1 cm, 2.5 % at 2 cm: every run checks that H_p is the surface less half a
  // spacing (the offset is first order in d0), the coarse runs hold the probes to H_p.
  EXPECT_NEAR(hs - hp, 0.5 * d0, 0.1 * d0) << "H_s - H_p";
  const double href = probes == Reference::Particles ? hp : hs;
  for (std::size_t k = 0; k < np; ++k) {
    if (scene.probes[k].type != ProbeSpec::Type::Pressure) continue;
    const double z = scene.probes[k].at[D - 1];
    const double expect = rho * g * (href - z);
    EXPECT_NEAR(sum[k] / samples, expect, 0.02 * rho * g * H)
        << scene.probes[k].name << " (z = " << z << " m, reference surface " << href << " m)";
  }
  EXPECT_LT(rms_max, 0.005 * c) << "speed RMS";
  EXPECT_LT(speed_max, 0.03 * c) << "max speed";
  EXPECT_EQ(sim.counts().fluid, fluid0) << "fluid particles lost";
  EXPECT_EQ(sim.boundary_counts().fluid_in_walls_max, 0) << "fluid inside a wall";
  EXPECT_EQ(sim.boundary_counts().fluid_outside_domain_max, 0) << "fluid outside the domain";
}

/// The 2D scene's tank narrowed to `width` (water H = 0.4 m, walls 4 spacings above it) at
/// spacing d0 and step dt, the probes and the height gauge moved to its centre line.
std::vector<std::string> narrow_tank_2d(double width, double d0, double dt) {
  const std::string w = std::to_string(width), xc = std::to_string(0.5 * width);
  std::vector<std::string> ov = {
      "particles.spacing=" + std::to_string(d0),
      "time.dt=" + std::to_string(dt),
      "domain.max=[" + std::to_string(width + 0.05) + ",0.6]",
      "geometry.fluid.0.max=[" + w + ",0.4]",
      "geometry.walls.0.max=[" + w + "," + std::to_string(0.4 + 4 * d0) + "]",
      "probes.5.x=" + xc};
  const std::array<const char*, 5> z = {"0.02", "0.10", "0.20", "0.30", "0.36"};
  for (std::size_t k = 0; k < z.size(); ++k)
    ov.push_back("probes." + std::to_string(k) + ".at=[" + xc + "," + z[k] + "]");
  return ov;
}

/// The 3D scene's tank narrowed to a column `width` square holding water `depth` deep (walls 4
/// spacings above it) at spacing d0 and step dt, the probes at the heights of the 2D scene's
/// scaled by depth / 0.4 m on its axis, the height gauge there too.
std::vector<std::string> column_3d(double width, double depth, double d0, double dt) {
  const std::string w = std::to_string(width), xc = std::to_string(0.5 * width);
  std::vector<std::string> ov = {
      "particles.spacing=" + std::to_string(d0),
      "time.dt=" + std::to_string(dt),
      "domain.min=[-0.05,-0.05,-0.05]",
      "domain.max=[" + std::to_string(width + 0.05) + "," + std::to_string(width + 0.05) + "," +
          std::to_string(depth + 0.1) + "]",
      "geometry.fluid.0.max=[" + w + "," + w + "," + std::to_string(depth) + "]",
      "geometry.walls.0.max=[" + w + "," + w + "," + std::to_string(depth + 4 * d0) + "]",
      "probes.5.x=" + xc};
  const std::array<double, 5> z = {0.02, 0.10, 0.20, 0.30, 0.36};
  for (std::size_t k = 0; k < z.size(); ++k) {
    const std::string probe = "probes." + std::to_string(k),
                      zk = std::to_string(z[k] * depth / 0.4);
    ov.push_back(probe + ".at=[" + xc + "," + xc + "," + zk + "]");
    ov.push_back(probe + ".name=p_z" + zk);
  }
  return ov;
}

}  // namespace

// Settles by t = 10 sqrt(H/g) = 2.02 s, averaged to 2.5 s.
TEST(Hydrostatic, Tank2D) {
  run_hydrostatic<2>("hydrostatic_2d.yaml", 2.5, 10.0 * std::sqrt(0.4 / 9.81), Reference::Surface,
                     Reference::Particles);
}

// Particle shifting with velocity scaling (D_i = C h |u_i| dt) leaves still water at rest: the
// fixed shift (D = C h^2) puts this tank at 0.51 m/s by 0.25 s and a particle out of the domain
// at 0.79 s (docs/method.md, step 10). At d0 = 2 cm (20 particles deep), averaged from 1 s to 2 s;
// as in the coarse 3D tank the probes are checked against H_p (at this spacing H_s - H_p = d0 / 2
// is 2.5 % of rho g H).
TEST(Hydrostatic, Tank2DStaysAtRestWithVelocityScaledShifting) {
  run_hydrostatic<2>("hydrostatic_2d.yaml", 2.0, 1.0, Reference::Particles, Reference::Particles,
                     {"particles.spacing=0.02", "domain.min=[-0.1,-0.1]", "domain.max=[0.5,0.6]",
                      "shifting.enabled=true", "shifting.scaling=velocity"});
}

// Issue 3: the wall layers against the measured surface H_s. At d0 = 5 mm (80 particles deep, in a
// tank 4 cm wide so that it costs about what Tank2D does) the offset rho g d0 / 2 of p = 0 at the
// free-surface particles is 0.6 % of rho g H, below the 1 % asserted (at d0 = 1 cm, Tank2D, it is
// 1.25 %). dt = 2.5e-4 s keeps dt / d0 of the 2D scene: at 5e-4 s the same tank 5 cm wide broke
// up at 1.13 s. Settles by 10 sqrt(H/g) = 2.02 s, averaged to 2.1 s.
TEST(Hydrostatic, NarrowTank2DWallsAgainstSurface) {
  run_hydrostatic<2>("hydrostatic_2d.yaml", 2.1, 10.0 * std::sqrt(0.4 / 9.81), Reference::Surface,
                     Reference::Surface, narrow_tank_2d(0.04, 0.005, 2.5e-4));
}

// Issue 2 in 3D: 40 particles deep (d0 = 5 mm, H = 0.2 m in a column 6 x 6 particles across),
// settled by 10 sqrt(H/g) = 1.43 s, averaged to 1.5 s, the probes against H_s (the offset is
// 1.25 % of rho g H), the wall layers against H_p (against H_s they would be 1.25 % off, above
// the 1 %). dt = 2.5e-4 s as in the 2D tank at this spacing. Too long for the CI (long tier).
TEST(Hydrostatic, Column3DFortyDeep) {
  run_hydrostatic<3>("hydrostatic_3d.yaml", 1.5, 10.0 * std::sqrt(0.2 / 9.81), Reference::Surface,
                     Reference::Particles, column_3d(0.03, 0.2, 0.005, 2.5e-4));
}

// Issue 2 in 3D in the CI: a layer 40 particles deep (d0 = 2.5 mm, H = 0.1 m) over a floor,
// periodic along x and y (inputs/hydrostatic_layer_3d.yaml, 8 x 8 x 40 fluid particles), settled
// by 10 sqrt(H/g) = 1.01 s, averaged to 1.1 s; the probes against H_s, the floor against H_p (the
// half-spacing offset, 1.25 % of rho g H, is above the walls' 1 %). No side walls: those are in
// Tank3D and Column3DFortyDeep.
TEST(Hydrostatic, Layer3DFortyDeep) {
  run_hydrostatic<3>("hydrostatic_layer_3d.yaml", 1.1, 10.0 * std::sqrt(0.1 / 9.81),
                     Reference::Surface, Reference::Particles);
}

// The 3D tank at d0 = 2 cm (6 x 6 x 20 fluid particles) so that the CI can afford it: averaged
// from 0.4 s (2 sqrt(H/g)) to 0.6 s.
TEST(Hydrostatic, Tank3D) {
  run_hydrostatic<3>("hydrostatic_3d.yaml", 0.6, 0.4, Reference::Particles, Reference::Particles,
                     {"particles.spacing=0.02"});
}
