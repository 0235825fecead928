#pragma once
/// Checkpoints: the complete state of a run in one parallel HDF5 file (docs/output-format.md).
/// Every per-particle array of `Particles<D>::for_each_field` is stored, in each rank's order,
/// with the rank that owned the particle, so that a restart at the same rank count puts every
/// particle back where it was; at another rank count the particles are spread evenly and the
/// domain migrates them. Files are written to `<path>.tmp` and renamed over `path` by rank 0
/// after every rank has closed the file, so a crash during a write leaves the previous file
/// intact.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sisph/core/particles.hpp"

namespace sisph {

/// Everything of a run's state that is not per particle.
struct CheckpointHeader {
  std::string scene;                   ///< the scene's name
  int dimension = 2;                   ///< 2 or 3
  int ranks = 1;                       ///< the rank count that wrote the file
  double time = 0.0;                   ///< simulated time [s]
  std::int64_t step = 0;               ///< steps taken
  double dt = 0.0;                     ///< the last step [s]
  double next_output = 0.0;            ///< time of the next particle output [s]
  double next_checkpoint = 0.0;        ///< time of the next interval checkpoint [s]
  std::int64_t last_output_step = -1;  ///< step of the last particle output
  std::int64_t outputs_written = 0;    ///< particle files written so far
  std::int64_t repartitions = 0;       ///< Zoltan re-partitions so far
  std::string reason;                  ///< why it was written: interval, signal, failure, ...
  /// Counts the solver carries on over a restart (the fluid removed at the domain's sides): an
  /// attribute written when not empty; a file without it reads as empty.
  std::vector<double> run_counts;
  /// The resolved scene of the run (scene_to_yaml), against which a restart is checked
  /// (config/restart_rules.hpp): an attribute written when not empty; empty in older files.
  std::string scene_yaml;
};

/// What read_checkpoint returns on each rank.
template <int D>
struct CheckpointState {
  CheckpointHeader header;
  Particles<D> particles;  ///< this rank's share (all owned, no ghosts)
  /// This rank's partition state as written (Domain::partition_state), only when the file was
  /// written at the reading rank count; empty otherwise.
  std::vector<char> partition;
  std::vector<int> ppe_iterations;  ///< PPE iterations of every step so far (every rank)
  std::vector<double> body_state;   ///< the rigid bodies' state (every rank; empty without bodies)
  bool same_rank_count = false;     ///< the file was written at the reading rank count
};

/// Writes the owned particles of every rank (collective). `partition` is this rank's partition
/// state, `ppe_iterations` and `body_state` (the rigid bodies, solver/body_coupling.hpp) the same
/// on every rank (rank 0's are stored). Throws RunError naming the
/// file on failure (on every rank); `path` is then untouched.
template <int D>
void write_checkpoint(MPI_Comm comm, const std::filesystem::path& path,
                      const CheckpointHeader& header, Particles<D>& particles,
                      const std::vector<char>& partition, const std::vector<int>& ppe_iterations,
                      const std::vector<double>& body_state = {});

/// Reads a checkpoint written by write_checkpoint (collective). Throws InputError naming the file
/// when it cannot be opened, is not a checkpoint, has another dimension, or holds other
/// per-particle fields than this build's Particles<D>.
template <int D>
CheckpointState<D> read_checkpoint(MPI_Comm comm, const std::filesystem::path& path);

/// The header alone (serial; any rank). Throws InputError as read_checkpoint.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& path);

}  // namespace sisph
