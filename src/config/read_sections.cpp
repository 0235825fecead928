// The scene's mappings of single values: domain, fluid, particles, time, pressure, shifting,
// boundary, coupling, output.
#include <cmath>

#include "sections.hpp"

namespace sisph::config {

void read_domain(const Reader& r, const MapView& root, Scene& s) {
  const MapView m(r, root.need("domain"));
  m.allow_schema("domain");
  const int dim = s.dimension;
  s.domain.lo = r.vector(m.need("min"), dim);
  const Item max_item = m.need("max");
  s.domain.hi = r.vector(max_item, dim);
  check_box(r, max_item, s.domain.lo, s.domain.hi, dim);
  if (const auto p = m.get("periodic")) s.domain.periodic = r.booleans(*p, dim);
  s.domain.imbalance_tolerance =
      m.number("imbalance_tolerance", s.domain.imbalance_tolerance, Range{1.0, kInf, true, true});
  s.domain.outflow = m.choice("outflow", kOutflows, s.domain.outflow);
}

void read_fluid(const Reader& r, const MapView& root, Scene& s) {
  const int dim = s.dimension;
  s.fluid = FluidParams{};
  // The default gravity points down the last axis: y in 2D, z in 3D.
  if (dim == 3) s.fluid.gravity = Vec3{0.0, 0.0, s.fluid.gravity[1]};
  const auto m = section(r, root, "fluid");
  if (!m) return;
  // Physical bounds: denser than any material (osmium: 22 600 kg/m^3) or a gravity of 1e5 g
  // would make pressures of no physical meaning, and at 1e308 the PPE's matrix overflows (KSP
  // DIVERGED_NANORINF in step 1, no key named).
  s.fluid.density = m->number("density", s.fluid.density, kPositive);
  if (s.fluid.density > kMaxDensity)
    r.fail(*m->get("density"), "must be at most " + fmt(kMaxDensity) +
                                   " kg/m^3 (denser than any material), got " +
                                   fmt(s.fluid.density));
  s.fluid.viscosity = m->number("viscosity", s.fluid.viscosity, kNonNegative);
  if (const auto g = m->get("gravity")) {
    s.fluid.gravity = r.vector(*g, dim);
    const double gn = std::hypot(s.fluid.gravity[0], s.fluid.gravity[1], s.fluid.gravity[2]);
    if (!(gn <= kMaxGravity))
      r.fail(*g, "its magnitude must be at most " + fmt(kMaxGravity) + " m/s^2 (1e5 g), got " +
                     fmt(gn));
  }
  s.fluid.turbulence = m->choice("turbulence", kTurbulence, s.fluid.turbulence);
  s.fluid.smagorinsky_coefficient =
      m->number("smagorinsky_coefficient", s.fluid.smagorinsky_coefficient, kPositive);
}

void read_particles(const Reader& r, const MapView& root, Scene& s) {
  const MapView m(r, root.need("particles"));
  m.allow_schema("particles");
  const Item spacing = m.need("spacing");
  s.particles.spacing = r.number(spacing, kPositive);
  // No particle fits in a domain narrower than the spacing (and a tank's layers would reach
  // infinity at spacing = 1e308): refused here, before anything is measured in spacings.
  for (int d = 0; d < s.dimension; ++d) {
    const double extent = s.domain.hi[d] - s.domain.lo[d];
    if (s.particles.spacing > extent)
      r.fail(spacing, "must be at most the domain's extent along " + std::string(kAxis[d]) + ", " +
                          fmt(extent) + ", got " + fmt(s.particles.spacing));
  }
  s.particles.h_factor = m.number("h_factor", s.particles.h_factor, Range{1.0, 2.5, false, false});
  s.particles.kernel = m.choice("kernel", kKernels, s.particles.kernel);
}

void read_time(const Reader& r, const MapView& root, Scene& s) {
  const MapView m(r, root.need("time"));
  m.allow_schema("time");
  s.time.end = r.number(m.need("end"), kPositive);
  // An empty `dt:` (or `--set time.dt=~`) means adaptive, like an absent one, so an override can
  // switch a fixed step back off.
  const auto dt = m.get("dt");
  s.time.dt = (dt && !dt->node.IsNull()) ? r.number(*dt, kPositive) : TimeParams{}.dt;
  s.time.cfl = m.number("cfl", s.time.cfl, Range{0.0, 1.0, true, false});
  s.time.dt_max = m.number("dt_max", s.time.dt_max, kPositive);
  s.time.dt_min = m.number("dt_min", s.time.dt_min, kPositive);
  if (!(s.time.dt_min < s.time.dt_max)) {
    const auto at = m.get("dt_min") ? m.get("dt_min") : m.get("dt_max");
    r.fail(*at,
           "dt_min = " + fmt(s.time.dt_min) + " must be less than dt_max = " + fmt(s.time.dt_max));
  }
  // A fixed step longer than the run would end it at t = dt, past time.end.
  if (s.time.dt > s.time.end)
    r.fail(*dt, "the fixed step must be at most time.end = " + fmt(s.time.end) + ", got " +
                    fmt(s.time.dt));
  // A run that could never end: more steps than any machine takes (1e9 steps of even 1e4
  // particles are 1e13 particle updates, years at today's rates).
  if (s.time.dt > 0.0 && !(s.time.end / s.time.dt <= kMaxSteps))
    r.fail(*dt, "the fixed step " + fmt(s.time.dt) + " s makes " + fmt(s.time.end / s.time.dt) +
                    " steps to time.end = " + fmt(s.time.end) + " s, more than " + fmt(kMaxSteps));
}

void read_pressure(const Reader& r, const MapView& root, Scene& s) {
  s.pressure = PressureParams{};
  const auto m = section(r, root, "pressure");
  if (!m) return;
  if (const auto it = m->get("alpha")) {
    // Above 2/3 the density term's correction overshoots: the deviation at x* already holds the
    // predicted motion that the divergence term takes back out, and a density mode then grows
    // every step whatever dt (docs/method.md, step 5; measured: 0.75 blows up, 0.7 holds).
    s.pressure.alpha = r.number(*it, kNonNegative);
    if (s.pressure.alpha > kAlphaLimit)
      r.fail(*it, "must be at most 2/3, got " + fmt(s.pressure.alpha) +
                      ": above 2/3 the density-deviation term overshoots and grows every step "
                      "(docs/method.md, step 5)");
  }
  s.pressure.free_surface_threshold =
      m->number("free_surface_threshold", s.pressure.free_surface_threshold, kOpenUnit);
  s.pressure.free_surface_divergence =
      m->number("free_surface_divergence", s.pressure.free_surface_divergence, kNonNegative);
  s.pressure.no_tension = m->boolean("no_tension", s.pressure.no_tension);
  s.pressure.gradient_correction =
      m->boolean("gradient_correction", s.pressure.gradient_correction);
  s.pressure.solver.rtol = m->number("rtol", s.pressure.solver.rtol, kOpenUnit);
  s.pressure.solver.atol = m->number("atol", s.pressure.solver.atol, kNonNegative);
  s.pressure.solver.max_iterations =
      m->integer("max_iterations", s.pressure.solver.max_iterations, 1);
  s.pressure.solver.ksp_type =
      std::string(m->choice("ksp_type", kKspTypes, std::string_view(s.pressure.solver.ksp_type)));
  s.pressure.solver.pc_type =
      std::string(m->choice("pc_type", kPcTypes, std::string_view(s.pressure.solver.pc_type)));
  s.pressure.solver.amg_reuse_steps =
      m->integer("amg_reuse_steps", s.pressure.solver.amg_reuse_steps, 1);
  s.pressure.solver.smoother =
      std::string(m->choice("smoother", kSmoothers, std::string_view(s.pressure.solver.smoother)));
}

void read_boundary(const Reader& r, const MapView& root, Scene& s) {
  s.boundary = BoundaryParams{};
  const auto m = section(r, root, "boundary");
  if (!m) return;
  s.boundary.interpolation = m->choice("interpolation", kInterpolations, s.boundary.interpolation);
  s.boundary.repulsion = m->boolean("repulsion", s.boundary.repulsion);
}

void read_coupling(const Reader& r, const MapView& root, Scene& s) {
  s.coupling = CouplingParams{};
  const auto m = section(r, root, "coupling");
  if (!m) return;
  s.coupling.tolerance = m->number("tolerance", s.coupling.tolerance, kPositive);
  s.coupling.max_iterations = m->integer("max_iterations", s.coupling.max_iterations, 1);
}

void read_shifting(const Reader& r, const MapView& root, Scene& s) {
  s.shifting = ShiftingParams{};
  const auto m = section(r, root, "shifting");
  if (!m) return;
  s.shifting.enabled = m->boolean("enabled", s.shifting.enabled);
  s.shifting.scaling = m->choice("scaling", kShiftScalings, s.shifting.scaling);
  s.shifting.coefficient = m->number("coefficient",
                                     s.shifting.scaling == ShiftingParams::Scaling::Fixed
                                         ? s.shifting.coefficient
                                         : ShiftingParams::kVelocityCoefficient,
                                     kPositive);
}

namespace {

/// An output or checkpoint interval (0: none) of at least the smallest step the run can take
/// (time.dt when fixed, else time.dt_min) and 1e-9 time.end (the recorder's tolerance): below
/// either, the next output time, advanced by the interval until it passes t, stops moving.
double read_interval(const Reader& r, const MapView& m, const char* key, double fallback,
                     const TimeParams& time) {
  const double v = m.number(key, fallback, kNonNegative);
  const auto given = m.get(key);
  if (!given || v == 0.0) return v;
  const bool fixed = time.dt > 0.0;
  const double step = fixed ? time.dt : time.dt_min;
  if (v < step)
    r.fail(*given, "must be 0 (none) or at least the smallest time step, " +
                       std::string(fixed ? "time.dt" : "time.dt_min") + " = " + fmt(step) +
                       ", got " + fmt(v));
  if (v < 1e-9 * time.end)
    r.fail(*given, "must be 0 (none) or at least 1e-9 time.end = " + fmt(1e-9 * time.end) +
                       ", got " + fmt(v));
  return v;
}

}  // namespace

void read_output(const Reader& r, const MapView& root, Scene& s) {
  s.output = OutputParams{};
  const auto m = section(r, root, "output");
  if (!m) return;
  s.output.interval = read_interval(r, *m, "interval", s.output.interval, s.time);
  s.output.particles = m->boolean("particles", s.output.particles);
  s.output.progress_interval =
      m->number("progress_interval", s.output.progress_interval, kNonNegative);
  s.output.checkpoint_interval =
      read_interval(r, *m, "checkpoint_interval", s.output.checkpoint_interval, s.time);
}

}  // namespace sisph::config
