// The particle files a run writes against docs/output-format.md: the set of datasets equals the
// table of the section "Particle files", each with the shape and integer type the table gives;
// `kind` codes are those of sisph::Kind; `body` and `wall` hold the scene indices of body and wall
// particles and -1 elsewhere; 2D velocities have a zero z component. The run: a tank, a box wall
// and two bodies, two steps, on 1 and 2 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sisph/config/scene_loader.hpp"
#include "sisph/core/mpi.hpp"
#include "sisph/io/particle_writer.hpp"
#include "sisph/solver/simulation.hpp"
#include "temp_dir.hpp"

namespace {

using namespace sisph;

constexpr const char* kScene = R"(name: fields
dimension: 2
domain: {min: [-0.1, -0.1], max: [0.7, 0.5]}
particles: {spacing: 0.02}
time: {end: 0.002, dt: 0.001}
output: {interval: 0.001}
geometry:
  fluid:
    - {min: [0, 0], max: [0.6, 0.2]}
  walls:
    - {type: tank, min: [0, 0], max: [0.6, 0.4], layers: 3}
    - {type: box, min: [0.5, 0], max: [0.56, 0.1]}
bodies:
  - {name: left, shape: {type: box, size: [0.08, 0.06]}, density: 500, position: [0.15, 0.2]}
  - {name: right, shape: {type: box, size: [0.06, 0.06]}, density: 500, position: [0.35, 0.2],
     motion: fixed}
)";

struct DocRow {
  std::string shape, type, content;
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  std::getline(ss, c, '|');  // before the first bar
  while (std::getline(ss, c, '|')) {
    const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? std::string() : c.substr(b, e - b + 1));
  }
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

/// The table of datasets in the section "## Particle files" of docs/output-format.md: name (the
/// backticked first cell) -> shape, type and content.
std::map<std::string, DocRow> doc_table() {
  std::ifstream in(std::string(SISPH_SOURCE_DIR) + "/docs/output-format.md");
  if (!in) throw std::runtime_error("cannot open docs/output-format.md");
  std::map<std::string, DocRow> rows;
  std::string line;
  bool in_section = false, in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      if (in_section) break;
      in_section = line.rfind("## Particle files", 0) == 0;
      continue;
    }
    if (!in_section) continue;
    if (line.rfind("|", 0) != 0) {
      if (in_table) break;  // the first table of the section only
      continue;
    }
    const auto c = cells(line);
    if (!in_table) {
      in_table = true;
      if (c.empty() || c[0] != "dataset" || c.size() < 5 || c[1] != "shape" || c[2] != "type")
        throw std::runtime_error("the particle table's header is not dataset | shape | type | ...");
      continue;
    }
    if (c[0].find_first_not_of("-:") == std::string::npos) continue;  // the separator
    if (c.size() < 5 || c[0].size() < 3 || c[0].front() != '`' || c[0].back() != '`')
      throw std::runtime_error("malformed row of the particle table: " + line);
    rows[c[0].substr(1, c[0].size() - 2)] = {c[1], c[2], c[4]};
  }
  return rows;
}

std::vector<std::size_t> doc_shape(const std::string& shape, std::size_t n, std::size_t dim) {
  if (shape == "N") return {n};
  if (shape == "N x dim") return {n, dim};
  if (shape.rfind("N x ", 0) == 0) return {n, std::stoul(shape.substr(4))};
  throw std::runtime_error("unknown shape in the particle table: " + shape);
}

class ParticleFields : public ::testing::Test {
 protected:
  void SetUp() override {
    if (comm_rank(MPI_COMM_WORLD) == 0) std::ofstream(dir_.path() / "fields.yaml") << kScene;
    MPI_Barrier(MPI_COMM_WORLD);
    const Scene scene = load_scene(dir_.path() / "fields.yaml");
    Simulation<2> sim(MPI_COMM_WORLD, scene, {dir_.path(), {}, false});
    sim.run();
  }
  test::SharedTempDir dir_{MPI_COMM_WORLD};
};

TEST_F(ParticleFields, DatasetsAreThoseTheDocumentLists) {
  if (comm_rank(MPI_COMM_WORLD) != 0) return;
  const auto doc = doc_table();
  ASSERT_FALSE(doc.empty());
  const auto file = dir_.path() / "particles_000001.h5";
  const auto names = read_particle_dataset_names(file);
  std::set<std::string> in_doc, in_file(names.begin(), names.end());
  for (const auto& [name, row] : doc) in_doc.insert(name);
  EXPECT_EQ(in_file, in_doc);
  const std::size_t n = read_particle_dataset_shape(file, "position").at(0);
  ASSERT_GT(n, 0U);
  for (const auto& [name, row] : doc) {
    if (in_file.count(name) == 0) continue;
    EXPECT_EQ(read_particle_dataset_shape(file, name), doc_shape(row.shape, n, 2)) << name;
    if (row.type.rfind("int32", 0) == 0) {
      EXPECT_NO_THROW(read_particle_dataset_int32(file, name)) << name;
    } else if (row.type.rfind("int64", 0) == 0) {
      EXPECT_NO_THROW(read_particle_dataset_int64(file, name)) << name;
    } else {
      EXPECT_EQ(row.type, "float64") << name;
      EXPECT_THROW(read_particle_dataset_int32(file, name), std::runtime_error) << name;
      EXPECT_THROW(read_particle_dataset_int64(file, name), std::runtime_error) << name;
    }
  }
  // The kind codes the table gives are the enum's.
  const std::string& kinds = doc.at("kind").content;
  for (const auto& [code, word] : {std::pair{static_cast<int>(Kind::Fluid), "fluid"},
                                   std::pair{static_cast<int>(Kind::Wall), "wall"},
                                   std::pair{static_cast<int>(Kind::Body), "body"}})
    EXPECT_NE(kinds.find(std::to_string(code) + " " + word), std::string::npos) << kinds;
}

TEST_F(ParticleFields, BodyAndWallIndicesAndPlanarVelocity) {
  if (comm_rank(MPI_COMM_WORLD) != 0) return;
  for (const char* name : {"particles_000000.h5", "particles_000002.h5"}) {
    const auto file = dir_.path() / name;
    const auto kind = read_particle_dataset_int32(file, "kind");
    const auto body = read_particle_dataset_int32(file, "body");
    const auto wall = read_particle_dataset_int32(file, "wall");
    const auto vel = read_particle_dataset(file, "velocity");
    ASSERT_EQ(body.size(), kind.size());
    ASSERT_EQ(wall.size(), kind.size());
    ASSERT_EQ(vel.size(), 3 * kind.size());
    std::set<int> bodies, walls;
    for (std::size_t i = 0; i < kind.size(); ++i) {
      const bool is_body = kind[i] == static_cast<int>(Kind::Body);
      const bool is_wall = kind[i] == static_cast<int>(Kind::Wall);
      EXPECT_EQ(body[i] >= 0, is_body) << name << " row " << i;
      EXPECT_EQ(wall[i] >= 0, is_wall) << name << " row " << i;
      if (!is_body) {
        EXPECT_EQ(body[i], -1);
      }
      if (!is_wall) {
        EXPECT_EQ(wall[i], -1);
      }
      if (is_body) bodies.insert(body[i]);
      if (is_wall) walls.insert(wall[i]);
      EXPECT_EQ(vel[3 * i + 2], 0.0);
    }
    EXPECT_EQ(bodies, (std::set<int>{0, 1})) << name;
    EXPECT_EQ(walls, (std::set<int>{0, 1})) << name;
  }
  // The free body falls in the first steps: velocities are written, not zeros.
  const auto vel = read_particle_dataset(dir_.path() / "particles_000002.h5", "velocity");
  EXPECT_GT(*std::max_element(vel.begin(), vel.end()) - *std::min_element(vel.begin(), vel.end()),
            0.0);
}

}  // namespace
