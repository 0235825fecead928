#pragma once
/// What a restart may change in the scene of the run it continues (docs/reliability.md,
/// "Restart rules"): the end time and the other time-step settings, the outputs, the solvers'
/// options (pressure.rtol, atol, max_iterations, ksp_type, pc_type, amg_reuse_steps, smoother,
/// coupling.*) and domain.imbalance_tolerance and domain.outflow. Everything else (dimension,
/// domain box, fluid, particles, the method's pressure and shifting settings, boundary, geometry,
/// bodies, contact, probes) is the state's and may not change.
#include <string>

#include "sisph/scene/scene.hpp"

namespace sisph {

/// The first key whose value differs between the scene a checkpoint was written with and the
/// scene of its restart but may not change, with both values (`particles.spacing: ...`); empty
/// when the restart is allowed. A list (geometry, bodies, contact, probes) is named as a whole.
std::string restart_change(const Scene& written, const Scene& now);

}  // namespace sisph
