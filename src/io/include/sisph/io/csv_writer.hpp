#pragma once
/// Time series as CSV (probes.csv, bodies.csv): a header line, then one row per call. Only the
/// rank that opened it writes; values are written with full precision (%.10g).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sisph {

class CsvWriter {
 public:
  /// A writer that is not open; row() on it throws.
  CsvWriter() = default;
  /// Creates (truncates) `file` and writes the header `columns` joined by commas. Throws
  /// std::runtime_error naming the file if it cannot be opened, or if `columns` is empty or a
  /// column name contains a comma, quote or line break (the file would not parse back).
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);
  /// Appends one row (one value per column, %.10g, independent of the C locale) and flushes, so
  /// the series can be watched during a run and survives a crash. Throws std::runtime_error on a
  /// wrong number of values, if the writer is not open, or if the write fails.
  void row(const std::vector<double>& values);
  /// Continues `file` for a run restarted at time `until`: keeps its header (which must be
  /// `columns`) and the rows whose first value is <= until (those written after the checkpoint
  /// are dropped), then appends as row() does. Throws std::runtime_error naming the file if it
  /// cannot be read or has another header.
  static CsvWriter resume(const std::filesystem::path& file,
                          const std::vector<std::string>& columns, double until);
  [[nodiscard]] bool is_open() const { return out_.is_open(); }
  [[nodiscard]] const std::filesystem::path& path() const { return file_; }

 private:
  std::ofstream out_;
  std::filesystem::path file_;
  std::size_t ncol_ = 0;
};

}  // namespace sisph
