#pragma once
/// The smoothing kernels a scene can choose (sph/kernel.hpp implements them).

namespace sisph {

enum class KernelType { WendlandC2, CubicSpline };

}  // namespace sisph
