// Private to the solver module: the stages of the time step, in the order docs/method.md gives
// its steps. Each reads what the stages before it made in the step state and writes its own
// products (step_state.hpp); optional physics is a stage of its own that the scene switches on.
#pragma once

#include "../step_state.hpp"

namespace sisph::stages {

// ---- Bodies before the fluid (body_stages.cpp) ----
/// The bodies' trial motion over the step from their load guess (the last step's), and the trial
/// positions x* of their particles.
template <int D>
struct BodyTrial final : Stage<D> {
  BodyTrial() : Stage<D>("Body trial", &PhaseTimes::bodies) {}
  void run(StepState<D>& s) override;
};

// ---- Predictor (predictor.cpp) ----
/// The walls' motion at the start of the step and their rigid displacement over it.
template <int D>
struct WallMotionAtStart final : Stage<D> {
  WallMotionAtStart() : Stage<D>("Wall motion", &PhaseTimes::predictor) {}
  void run(StepState<D>& s) override;
};
/// Eddy viscosity (fluid.turbulence: smagorinsky): mu = nu + (Cs d0)^2 |S|.
template <int D>
struct EddyViscosity final : Stage<D> {
  EddyViscosity() : Stage<D>("Eddy viscosity", &PhaseTimes::predictor) {}
  void run(StepState<D>& s) override;
};
/// u* = u + dt (nu lap u + g + wall repulsion) for fluid, x* = x + dt u*; walls keep their
/// velocity and move rigidly.
template <int D>
struct Predictor final : Stage<D> {
  Predictor() : Stage<D>("Predictor", &PhaseTimes::predictor) {}
  void run(StepState<D>& s) override;
};

// ---- The pressure equation (pressure.cpp) ----
/// At x*: number density, gradient correction and the free-surface test in one pass.
template <int D>
struct FreeSurface final : Stage<D> {
  FreeSurface() : Stage<D>("Free surface", &PhaseTimes::free_surface) {}
  void run(StepState<D>& s) override;
};
/// Contact (scene `contact:`): fluid at x* in a gap narrower than contact.gap_width d0 between two
/// solids facing each other is carried by them: u* the solids' velocity there, its PPE row without
/// source (gap_fluid.cpp).
template <int D>
struct GapFluid final : Stage<D> {
  GapFluid() : Stage<D>("Gap fluid", &PhaseTimes::contact) {}
  void run(StepState<D>& s) override;
};
/// Walls at t + dt, bodies on trial, and the extrapolated wall-pressure rows.
template <int D>
struct WallPressureRows final : Stage<D> {
  WallPressureRows() : Stage<D>("Wall rows", &PhaseTimes::wall_rows) {}
  void run(StepState<D>& s) override;
};
/// Fluid in pockets of the PPE, unknowns that refer only to each other (ppe/pockets.hpp), goes
/// on the free surface: their rows would be singular.
template <int D>
struct FluidPockets final : Stage<D> {
  FluidPockets() : Stage<D>("Fluid pockets", &PhaseTimes::ppe_rows) {}
  void run(StepState<D>& s) override;
};
/// The PPE's rows numbered over the ranks (ppe/ppe_rows.hpp), ghosts by halo.
template <int D>
struct NumberRows final : Stage<D> {
  NumberRows() : Stage<D>("PPE row numbers", &PhaseTimes::ppe_rows) {}
  void run(StepState<D>& s) override;
};
/// With tension allowed: the films on walls and the walls under them keep p >= 0
/// (boundary/wall_film.hpp).
template <int D>
struct WallFilms final : Stage<D> {
  WallFilms() : Stage<D>("Wall films", &PhaseTimes::films) {}
  void run(StepState<D>& s) override;
};
/// The PPE solved: once, or (free bodies) iterated with the bodies' loads until they agree.
/// Its parts run in order at every solve; the first is the solve itself.
template <int D>
struct CoupledPressure final : Stage<D> {
  explicit CoupledPressure(std::vector<std::unique_ptr<IterationPart<D>>> parts)
      : Stage<D>("Pressure", nullptr), parts_(std::move(parts)) {}
  void run(StepState<D>& s) override;

 private:
  std::vector<std::unique_ptr<IterationPart<D>>> parts_;
};
/// One PPE solve at the current marker velocities and wall rows: source, rows (assembled at the
/// first solve of the step, the right-hand side alone after), solve, clip, halo.
template <int D>
struct PressureSolve final : IterationPart<D> {
  bool run(StepState<D>& s) override;
};
/// The body loads of the solved pressure and the quasi-Newton update of the guess
/// (body_stages.cpp).
template <int D>
struct BodyLoads final : IterationPart<D> {
  bool run(StepState<D>& s) override;
};

// ---- Corrector and after (corrector.cpp) ----
/// Each owned particle's share of the step's work, for the next partition (Particles::load).
template <int D>
struct WorkLoads final : Stage<D> {
  WorkLoads() : Stage<D>("Work loads", &PhaseTimes::ppe_rows) {}
  void run(StepState<D>& s) override;
};
/// u = u* - dt / rho0 grad p; x = x_n + dt u; walls moved rigidly.
template <int D>
struct Corrector final : Stage<D> {
  Corrector() : Stage<D>("Corrector", &PhaseTimes::corrector) {}
  void run(StepState<D>& s) override;
};
/// Particle shifting (shifting.enabled).
template <int D>
struct Shifting final : Stage<D> {
  Shifting() : Stage<D>("Shifting", &PhaseTimes::shifting) {}
  void run(StepState<D>& s) override;
};
/// Every body advanced by its converged load, its particles placed (body_stages.cpp).
template <int D>
struct BodyEnd final : Stage<D> {
  BodyEnd() : Stage<D>("Body end", &PhaseTimes::bodies) {}
  void run(StepState<D>& s) override;
};
/// The gap's fluid (GapFluid) moved over the step by the solids' velocity at t + dt
/// (gap_fluid.cpp).
template <int D>
struct GapMotion final : Stage<D> {
  GapMotion() : Stage<D>("Gap motion", &PhaseTimes::contact) {}
  void run(StepState<D>& s) override;
};
/// Guards: non-finite values stop the run; fluid inside walls or outside the domain is counted
/// (against the walls and bodies at t + dt, kept as `solids_next` for the guards after it).
template <int D>
struct FluidGuards final : Stage<D> {
  FluidGuards() : Stage<D>("Fluid guards", &PhaseTimes::guards) {}
  void run(StepState<D>& s) override;
};
/// Contact (scene `contact:`): the sub-steps of the step counted, and a body deeper than
/// contact.penetration_limit d0 inside another solid stops the run with the pair named
/// (body_stages.cpp).
template <int D>
struct ContactGuard final : Stage<D> {
  ContactGuard() : Stage<D>("Contact guard", &PhaseTimes::guards) {}
  void run(StepState<D>& s) override;
};
/// Guard for the solids without contact: a moving body within a spacing of a wall or body that
/// is no contact solid (every one without `contact:`, a moving wall with it) stops the run
/// (body_stages.cpp).
template <int D>
struct BodiesClear final : Stage<D> {
  BodiesClear() : Stage<D>("Bodies clear", &PhaseTimes::guards) {}
  void run(StepState<D>& s) override;
};

/// The stages of a scene's step, in order (plan.cpp).
template <int D>
Stages<D> plan(const Scene& scene);

/// For a guard: the description of the offending particle with the lowest global id over all
/// ranks (`mine`: this rank's lowest, the int64 maximum if none), written by its owner with
/// `describe` and broadcast; empty when no rank has one. Collective.
std::string first_offender(MPI_Comm comm, std::int64_t mine,
                           const std::function<std::string()>& describe);

}  // namespace sisph::stages
