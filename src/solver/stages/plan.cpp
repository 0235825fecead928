// The list of a scene's stages: the time step as docs/method.md gives it, optional physics
// switched on by the scene.
#include "stages.hpp"

namespace sisph::stages {

template <int D>
Stages<D> plan(const Scene& scene) {
  const bool bodies = !scene.bodies.empty();
  const bool gaps = bodies && scene.contact.enabled && scene.contact.gap_width > 0.0;
  Stages<D> list;
  auto add = [&](bool on, auto stage) {
    if (on) list.push_back(std::move(stage));
  };
  add(bodies, std::make_unique<BodyTrial<D>>());
  add(true, std::make_unique<WallMotionAtStart<D>>());
  add(scene.fluid.turbulence == Turbulence::Smagorinsky, std::make_unique<EddyViscosity<D>>());
  add(true, std::make_unique<Predictor<D>>());
  add(true, std::make_unique<FreeSurface<D>>());
  add(gaps, std::make_unique<GapFluid<D>>());
  add(true, std::make_unique<WallPressureRows<D>>());
  add(true, std::make_unique<FluidPockets<D>>());
  add(true, std::make_unique<NumberRows<D>>());
  add(!scene.pressure.no_tension, std::make_unique<WallFilms<D>>());
  std::vector<std::unique_ptr<IterationPart<D>>> coupling;
  coupling.push_back(std::make_unique<PressureSolve<D>>());
  if (bodies) coupling.push_back(std::make_unique<BodyLoads<D>>());
  add(true, std::make_unique<CoupledPressure<D>>(std::move(coupling)));
  add(true, std::make_unique<WorkLoads<D>>());
  add(true, std::make_unique<Corrector<D>>());
  add(scene.shifting.enabled, std::make_unique<Shifting<D>>());
  add(bodies, std::make_unique<BodyEnd<D>>());
  add(gaps, std::make_unique<GapMotion<D>>());
  add(true, std::make_unique<FluidGuards<D>>());
  add(bodies && scene.contact.enabled, std::make_unique<ContactGuard<D>>());
  add(bodies, std::make_unique<BodiesClear<D>>());
  return list;
}

template Stages<2> plan<2>(const Scene&);
template Stages<3> plan<3>(const Scene&);

}  // namespace sisph::stages
