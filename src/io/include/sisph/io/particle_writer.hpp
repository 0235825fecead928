#pragma once
/// Particle output: one parallel HDF5 file per output time (every rank writes its owned particles
/// into its slice of each dataset, collectively), and an XDMF index (`particles.xmf`, a temporal
/// collection of Polyvertex grids) that ParaView opens. The layout is described in
/// docs/output-format.md.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace sisph {

/// One per-particle output field: `ncomp` numbers per particle, interleaved (x0 y0 x1 y1 ...).
/// The spans are borrowed: they only need to stay valid during ParticleWriter::write. Integer
/// fields are stored with their own width (int32 / int64) in the file.
struct OutputField {
  std::string name;
  int ncomp = 1;
  std::variant<std::span<const double>, std::span<const std::int32_t>,
               std::span<const std::int64_t>>
      data;
};

class ParticleWriter {
 public:
  /// `dir` must exist. `dim` is 2 or 3; positions are written with `dim` components (ParaView's
  /// XY / XYZ geometry). The communicator is duplicated, so the writer's collective calls never
  /// interfere with the caller's messages. Collective over `comm`.
  ParticleWriter(MPI_Comm comm, std::filesystem::path dir, int dim);
  ~ParticleWriter();
  ParticleWriter(const ParticleWriter&) = delete;
  ParticleWriter& operator=(const ParticleWriter&) = delete;

  /// Writes `particles_NNNNNN.h5` (NNNNNN = output index) holding `positions` (dim per local
  /// particle) and every field, plus attributes time and step, then rewrites `particles.xmf` so it
  /// lists every output so far. Field names are [A-Za-z0-9_-]+, unique, and neither `position` nor
  /// `connectivity` (the file's own datasets). Collective: every rank calls it, also ranks without
  /// particles, with the same field names, component counts and types, in the same order.
  /// Inconsistent arguments (sizes, field lists) throw std::runtime_error on every rank before
  /// anything is written. `time` is the simulation time [s].
  void write(double time, long step, std::span<const double> positions,
             const std::vector<OutputField>& fields);

  [[nodiscard]] int outputs_written() const;

  /// Continues a run restarted from a checkpoint: takes the first `outputs` particle files already
  /// in the directory as this writer's outputs (their metadata is read back on rank 0 to rebuild
  /// the index; fields in name order), so the next write() is number `outputs`. Files after them
  /// (written after the checkpoint) are overwritten as the run goes on. Collective; throws
  /// std::runtime_error naming a missing or unreadable file.
  void resume(int outputs);

  /// Directory the files go to, and the path of the XDMF index in it.
  [[nodiscard]] const std::filesystem::path& directory() const;
  [[nodiscard]] std::filesystem::path xdmf_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// File name (without directory) of output number `index`: `particles_%06d.h5`.
std::string particle_file_name(int index);

/// Reads back one dataset of a particle file (all particles, in file order, components
/// interleaved): for tests and tools. Serial (default file access), so call it on one rank only.
/// Integer datasets are converted to double.
std::vector<double> read_particle_dataset(const std::filesystem::path& file,
                                          const std::string& name);

/// As read_particle_dataset for integer fields, without conversion through double; throws
/// std::runtime_error if the dataset is not stored as a 32-bit (resp. 64-bit) signed integer.
std::vector<std::int32_t> read_particle_dataset_int32(const std::filesystem::path& file,
                                                      const std::string& name);
std::vector<std::int64_t> read_particle_dataset_int64(const std::filesystem::path& file,
                                                      const std::string& name);

/// Extent of a dataset as stored: {N} for scalar fields, {N, ncomp} otherwise. Serial.
std::vector<std::size_t> read_particle_dataset_shape(const std::filesystem::path& file,
                                                     const std::string& name);

/// Names of every dataset of a particle file (`position` and `connectivity` too), in name order.
/// Serial.
std::vector<std::string> read_particle_dataset_names(const std::filesystem::path& file);

/// The root-group attributes of a particle file. Serial.
struct ParticleFileHeader {
  double time = 0.0;      ///< simulation time [s]
  std::int64_t step = 0;  ///< time step number
};
ParticleFileHeader read_particle_header(const std::filesystem::path& file);

}  // namespace sisph
