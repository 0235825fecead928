#pragma once
/// The stabilised ISPH time step (docs/method.md) on a distributed particle set, with probes,
/// particle output and the run summary.
#include <mpi.h>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sisph/core/particles.hpp"
#include "sisph/scene/scene.hpp"
#include "sisph/solver/body_coupling.hpp"
#include "sisph/solver/setup.hpp"

namespace sisph {

struct RunOptions {
  std::filesystem::path out_dir;  ///< where outputs go; empty = write no files
  std::string command_line;       ///< for provenance
  bool progress = true;           ///< print progress lines (rank 0)
  /// The resolved scene as YAML (scene_to_yaml): written to scene.resolved.yaml when the run
  /// starts (after a restart's checks) and into every checkpoint; empty = neither.
  std::string resolved_scene{};
};

/// Wall seconds spent in each phase of the step (this rank): the stages of the step
/// (docs/architecture.md) and the outputs between steps.
struct PhaseTimes {
  double neighbours = 0, halo = 0, predictor = 0, free_surface = 0, wall_rows = 0, ppe_rows = 0,
         films = 0, ppe_assembly = 0, ppe_setup = 0, ppe_solve = 0, corrector = 0, shifting = 0,
         bodies = 0, contact = 0, guards = 0, probes = 0, output = 0;
};

/// Fluid particles found where they must never be, counted after every step (all ranks).
struct BoundaryCounts {
  long fluid_in_walls_max = 0;         ///< most fluid particles inside wall solids at one step
  long steps_with_fluid_in_walls = 0;  ///< steps with any
  long last_fluid_in_walls = 0;        ///< at the last step
  long fluid_outside_domain_max = 0;   ///< most outside a non-periodic side at one step
  long markers_in_solid_max = 0;       ///< most virtual markers inside another wall at one step
  long fluid_pockets_max = 0;          ///< most fluid particles in PPE pockets at one step
  long steps_with_fluid_pockets = 0;   ///< steps with any
  /// Fluid removed outside a non-periodic side (domain.outflow: remove), at the migrations.
  long fluid_removed = 0;
  long fluid_removed_max = 0;                ///< most removed at one step
  std::array<long, 6> fluid_removed_side{};  ///< by side: 2 k below axis k, 2 k + 1 above
  long first_removal_step = -1;              ///< the step that removed the first, -1: none
  double first_removal_time = 0.0;           ///< the time at its start [s]
  int first_removal_side = -1;               ///< the side of the first (its smallest index)
};

/// Contact (scene `contact:`) over the run: sub-steps of the bodies' motion and the deepest
/// penetration of a body into another solid.
struct ContactCounters {
  long steps = 0, substeps = 0, substeps_max = 0;
  double max_penetration = 0.0;  ///< m
  long gap_fluid_max = 0;        ///< most fluid particles in gaps between solids in a step
  long gap_fluid_steps = 0;      ///< steps with any
};

template <int D>
class Simulation {
 public:
  Simulation(MPI_Comm comm, const Scene& scene, RunOptions options = {});
  /// Continues the run saved in `checkpoint` (io/checkpoint.hpp) instead of generating particles.
  /// At the rank count that wrote it every particle returns to its rank and the partition is
  /// restored, so the continuation equals the uninterrupted run; at another rank count the domain
  /// distributes the particles. Throws InputError if the checkpoint is unreadable or belongs to
  /// another scene.
  Simulation(MPI_Comm comm, const Scene& scene, RunOptions options,
             const std::filesystem::path& checkpoint);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one time step. Collective.
  void step();
  /// Steps until the scene's end time, writing outputs; writes summary.json at the end. A stop
  /// signal (install_signal_handlers) ends it after the step it arrived in, with a checkpoint.
  void run();
  /// The signal that stopped run() early (the same on every rank), 0 if none.
  [[nodiscard]] int stopped_by_signal() const;

  [[nodiscard]] double time() const;
  [[nodiscard]] long steps() const;
  [[nodiscard]] double last_dt() const;
  [[nodiscard]] const Particles<D>& particles() const;
  /// Free-surface flag of each owned particle at the last step.
  [[nodiscard]] const std::vector<std::uint8_t>& free_surface() const;
  /// Probe values now, in the scene's probe order (collective).
  std::vector<double> probe_values();
  [[nodiscard]] ParticleCounts counts() const;
  [[nodiscard]] const PhaseTimes& phase_times() const;
  [[nodiscard]] const BoundaryCounts& boundary_counts() const;
  /// The rigid bodies: their state, hydrodynamic load of the last step, angle, iterations.
  [[nodiscard]] const BodyCoupling<D>& bodies() const;
  /// Contact's sub-steps and penetration so far (all zero without contact).
  [[nodiscard]] const ContactCounters& contact_counters() const;
  /// PPE iterations of every step so far.
  [[nodiscard]] const std::vector<int>& ppe_iterations() const;
  /// Solves so far that set the PPE preconditioner up (fewer than the steps with
  /// pressure.amg_reuse_steps > 1; since this run started, a restart counts anew).
  [[nodiscard]] long ppe_setups() const;
  /// Solves whose kept preconditioner failed and was set up anew for a second try.
  [[nodiscard]] long ppe_stale_preconditioners() const;
  /// The KSP and PC types of the last solve.
  [[nodiscard]] std::string solver_description() const;
  /// Writes summary.json into the output folder (collective; rank 0 writes).
  void write_summary();
  /// Writes the complete state to `file` (io/checkpoint.hpp; temporary name, then renamed).
  /// Collective.
  void write_checkpoint(const std::filesystem::path& file, const std::string& reason);
  /// Steps whose fixed dt exceeded the CFL limit (always 0 with an adaptive dt).
  [[nodiscard]] long cfl_violations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Installs the signal handlers of a run (docs/reliability.md, "Signals"): SIGUSR1 asks every
/// running Simulation to write a checkpoint at the end of its current step; SIGTERM, SIGINT and
/// SIGHUP to stop there, after writing a checkpoint and summary.json (a second one ends the
/// process at once). The ranks agree by a reduction once a step, so they act at the same step.
/// Call after PetscInitialize (PETSc installs handlers of its own for some of these).
void install_signal_handlers();
/// "SIGTERM", "SIGINT", "SIGHUP", "SIGUSR1" (else "a signal").
const char* signal_name(int sig);
/// What the handler does: asks for a checkpoint at the end of the current step (this process).
void request_checkpoint();

/// The version of sisph (the CMake project's) and `git describe --always --dirty` of the source
/// tree it was built from ("unknown" outside a git checkout): summary.json's provenance.
const char* version();
const char* git_commit();

/// Runs a scene to its end time with outputs in options.out_dir (dimension from the scene).
/// With a `checkpoint`, continues that run instead. Returns the stop signal that ended the run
/// early (Simulation::stopped_by_signal), 0 when it reached its end.
int run_scene(MPI_Comm comm, const Scene& scene, const RunOptions& options,
              const std::filesystem::path& checkpoint = {});

}  // namespace sisph
