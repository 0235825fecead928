// The restart rules (config/restart_rules.hpp): what a restart may change in its checkpoint's
// scene, and the key named when it changes what it may not.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sisph/config/restart_rules.hpp"
#include "sisph/config/scene_loader.hpp"

namespace sisph {
namespace {

const std::filesystem::path kScene =
    std::filesystem::path(SISPH_SOURCE_DIR) / "inputs" / "floating_box_2d.yaml";

Scene with(const std::vector<std::string>& overrides) { return load_scene(kScene, overrides); }

TEST(RestartRules, TheEndOutputsAndSolverOptionsMayChange) {
  const Scene written = with({});
  EXPECT_EQ(restart_change(written, written), "");
  EXPECT_EQ(restart_change(written, with({"time.end=9", "time.dt=1e-4", "output.interval=0.01",
                                          "output.checkpoint_interval=0.5", "pressure.rtol=1e-6",
                                          "pressure.ksp_type=gmres", "pressure.pc_type=jacobi",
                                          "coupling.tolerance=0.1", "domain.outflow=stop",
                                          "domain.imbalance_tolerance=1.3"})),
            "");
}

TEST(RestartRules, TheStateMayNotChange) {
  const Scene written = with({});
  const auto change = [&](const std::string& set) { return restart_change(written, with({set})); };
  EXPECT_EQ(change("particles.spacing=0.005"),
            "particles.spacing: a restart may not change it (the checkpoint's run has 0.01, the "
            "scene now 0.005)");
  EXPECT_EQ(change("fluid.density=998").rfind("fluid.density: ", 0), 0u);
  EXPECT_EQ(change("pressure.alpha=0.1").rfind("pressure.alpha: ", 0), 0u);
  EXPECT_EQ(change("domain.max=[0.5, 0.45]").rfind("domain.max: ", 0), 0u);
  EXPECT_EQ(change("geometry.fluid.0.max=[0.4, 0.16]").rfind("geometry: ", 0), 0u)
      << change("geometry.fluid.0.max=[0.4, 0.16]");
  EXPECT_NE(change("bodies.0.density=600")
                .find("bodies: a restart may not change it (first "
                      "difference: 'density: 500' in the checkpoint's "
                      "scene, 'density: 600' now)"),
            std::string::npos)
      << change("bodies.0.density=600");
}

}  // namespace
}  // namespace sisph
