// CsvWriter: header, %.10g rows, errors that name the file. Runs on rank 0 of the MPI test binary
// (the writer is serial by contract: only the rank that opened it writes).
#include <gtest/gtest.h>
#include <mpi.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sisph/io/csv_writer.hpp"
#include "temp_dir.hpp"

namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool is_rank0() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

std::string printf_10g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

TEST(CsvWriter, HeaderAndRows) {
  sisph::test::SharedTempDir dir(MPI_COMM_WORLD);
  if (!is_rank0()) return;
  const auto file = dir.path() / "probes.csv";
  {
    sisph::CsvWriter csv(file, {"time", "p_probe0", "u_probe0"});
    EXPECT_TRUE(csv.is_open());
    EXPECT_EQ(csv.path(), file);
    csv.row({0.0, 1.0 / 3.0, -2.5e-12});
    // Rows are flushed at once, so a running simulation's file is always complete.
    EXPECT_EQ(read_text(file), "time,p_probe0,u_probe0\n0,0.3333333333,-2.5e-12\n");
    csv.row({123456789012.0, 1e300, -0.0});
  }
  EXPECT_EQ(read_text(file),
            "time,p_probe0,u_probe0\n0,0.3333333333,-2.5e-12\n1.23456789e+11,1e+300,-0\n");
}

TEST(CsvWriter, MatchesPrintfTenSignificantDigits) {
  sisph::test::SharedTempDir dir(MPI_COMM_WORLD);
  if (!is_rank0()) return;
  const auto file = dir.path() / "values.csv";
  const std::vector<double> values{0.1,           2.0 / 3.0,
                                   1e-5,          1.5e-4,
                                   123456.789,    9999999999.0,
                                   99999999999.0, 1e10,
                                   1e-320,        std::numeric_limits<double>::max(),
                                   -7.25,         std::numeric_limits<double>::infinity()};
  std::vector<std::string> columns;
  std::string expected;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::string name = "c";
    name += std::to_string(i);
    columns.push_back(name);
    if (i > 0) expected += ',';
    expected += columns.back();
  }
  expected += '\n';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) expected += ',';
    expected += printf_10g(values[i]);
  }
  expected += '\n';
  {
    sisph::CsvWriter csv(file, columns);
    csv.row(values);
  }
  EXPECT_EQ(read_text(file), expected);
}

TEST(CsvWriter, MoveAssignedWriterKeepsWriting) {
  // The solver holds a default-constructed writer and assigns the real one on its first row.
  sisph::test::SharedTempDir dir(MPI_COMM_WORLD);
  if (!is_rank0()) return;
  const auto file = dir.path() / "probes.csv";
  sisph::CsvWriter csv;
  EXPECT_FALSE(csv.is_open());
  csv = sisph::CsvWriter(file, {"time", "p"});
  ASSERT_TRUE(csv.is_open());
  csv.row({0.5, 2.0});
  EXPECT_EQ(read_text(file), "time,p\n0.5,2\n");
  EXPECT_THROW(csv.row({1.0}), std::runtime_error);
}

TEST(CsvWriter, Errors) {
  sisph::test::SharedTempDir dir(MPI_COMM_WORLD);
  if (!is_rank0()) return;
  const auto file = dir.path() / "bodies.csv";
  sisph::CsvWriter csv(file, {"time", "x"});
  try {
    csv.row({1.0});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bodies.csv"), std::string::npos) << e.what();
  }
  EXPECT_THROW(csv.row({1.0, 2.0, 3.0}), std::runtime_error);
  csv.row({1.0, 2.0});  // still usable after a rejected row

  const auto missing = dir.path() / "no_such_dir" / "probes.csv";
  try {
    sisph::CsvWriter bad(missing, {"time"});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(sisph::CsvWriter(dir.path() / "a.csv", {}), std::runtime_error);
  EXPECT_THROW(sisph::CsvWriter(dir.path() / "b.csv", {"a,b"}), std::runtime_error);

  sisph::CsvWriter closed;
  EXPECT_FALSE(closed.is_open());
  EXPECT_THROW(closed.row({}), std::runtime_error);
}

}  // namespace

TEST(CsvWriter, ResumeKeepsRowsUpToTheRestartTimeAndAppends) {
  sisph::test::SharedTempDir dir(MPI_COMM_WORLD);
  if (!is_rank0()) return;
  const auto file = dir.path() / "probes.csv";
  {
    sisph::CsvWriter csv(file, {"time", "p"});
    for (double t : {0.0, 0.1, 0.2, 0.3}) csv.row({t, 10 * t});
  }
  {
    // A restart from t = 0.2: the row at 0.3 was written after the checkpoint and goes.
    auto csv = sisph::CsvWriter::resume(file, {"time", "p"}, 0.2);
    EXPECT_EQ(read_text(file), "time,p\n0,0\n0.1,1\n0.2,2\n");
    csv.row({0.25, 2.5});
  }
  EXPECT_EQ(read_text(file), "time,p\n0,0\n0.1,1\n0.2,2\n0.25,2.5\n");
  EXPECT_THROW((void)sisph::CsvWriter::resume(file, {"time", "q"}, 1.0), std::runtime_error);
  EXPECT_THROW((void)sisph::CsvWriter::resume(dir.path() / "none.csv", {"time"}, 1.0),
               std::runtime_error);
}
