// ParticleWriter on 1, 2 and 4 ranks: every value written collectively (rank-dependent counts, one
// rank without particles) is read back serially on rank 0 and compared exactly; the XDMF index is
// parsed as XML and checked against the files it lists.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sisph/io/particle_writer.hpp"
#include "temp_dir.hpp"

namespace {

using sisph::OutputField;
using sisph::ParticleWriter;

int rank_of(MPI_Comm c) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}
int size_of(MPI_Comm c) {
  int s = 0;
  MPI_Comm_size(c, &s);
  return s;
}

/// Global index of this rank's first particle, given every rank's count.
std::int64_t first_index(const std::vector<int>& counts, int rank) {
  std::int64_t o = 0;
  for (int r = 0; r < rank; ++r) o += counts[static_cast<std::size_t>(r)];
  return o;
}

// Values as functions of the global index g (file order) and component c, so that rank 0 can
// check the whole file without knowing which rank wrote which row. Non-dyadic fractions make any
// conversion through float or text visible.
double pos_value(std::int64_t g, int c) { return static_cast<double>(g) / 3.0 + 10.0 * c - 1.0; }
double p_value(std::int64_t g) { return 1000.0 + static_cast<double>(g) / 7.0; }
double vel_value(std::int64_t g, int c) { return (c + 1) * 0.1 * static_cast<double>(g) - c; }
std::int32_t tag_value(std::int64_t g) { return static_cast<std::int32_t>(7 * g - 3); }
std::int32_t cell_value(std::int64_t g, int c) { return static_cast<std::int32_t>(-100 * g + c); }
std::int64_t gid_value(std::int64_t g) { return (std::int64_t{1} << 40) + 5 * g; }

/// This rank's particles and fields; the spans in `fields` point into the vectors.
struct LocalSet {
  int dim = 2;
  std::vector<double> x, p, vel;
  std::vector<std::int32_t> tag, cell;
  std::vector<std::int64_t> gid;
  std::vector<OutputField> fields;

  LocalSet(int d, std::int64_t first, int n) : dim(d) {
    for (std::int64_t g = first; g < first + n; ++g) {
      for (int c = 0; c < dim; ++c) x.push_back(pos_value(g, c));
      p.push_back(p_value(g));
      for (int c = 0; c < dim; ++c) vel.push_back(vel_value(g, c));
      tag.push_back(tag_value(g));
      for (int c = 0; c < 2; ++c) cell.push_back(cell_value(g, c));
      gid.push_back(gid_value(g));
    }
    fields = {{"p", 1, std::span<const double>(p)},
              {"velocity", dim, std::span<const double>(vel)},
              {"tag", 1, std::span<const std::int32_t>(tag)},
              {"cell", 2, std::span<const std::int32_t>(cell)},
              {"gid", 1, std::span<const std::int64_t>(gid)}};
  }
};

/// Checks every value of one particle file holding `n` particles made by LocalSet.
void check_file(const std::filesystem::path& file, int dim, std::int64_t n, double time,
                long step) {
  SCOPED_TRACE(file.string());
  using sisph::read_particle_dataset;
  const auto un = static_cast<std::size_t>(n);
  const auto udim = static_cast<std::size_t>(dim);

  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "position"),
            (std::vector<std::size_t>{un, udim}));
  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "p"), (std::vector<std::size_t>{un}));
  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "velocity"),
            (std::vector<std::size_t>{un, udim}));
  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "tag"), (std::vector<std::size_t>{un}));
  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "cell"), (std::vector<std::size_t>{un, 2}));
  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "gid"), (std::vector<std::size_t>{un}));
  EXPECT_EQ(sisph::read_particle_dataset_shape(file, "connectivity"),
            (std::vector<std::size_t>{un}));

  const auto x = read_particle_dataset(file, "position");
  const auto p = read_particle_dataset(file, "p");
  const auto vel = read_particle_dataset(file, "velocity");
  const auto tag = sisph::read_particle_dataset_int32(file, "tag");
  const auto tag_d = read_particle_dataset(file, "tag");
  const auto cell = sisph::read_particle_dataset_int32(file, "cell");
  const auto gid = sisph::read_particle_dataset_int64(file, "gid");
  ASSERT_EQ(x.size(), un * udim);
  ASSERT_EQ(p.size(), un);
  ASSERT_EQ(vel.size(), un * udim);
  ASSERT_EQ(tag.size(), un);
  ASSERT_EQ(tag_d.size(), un);
  ASSERT_EQ(cell.size(), un * 2);
  ASSERT_EQ(gid.size(), un);
  // Vertex cell i is particle i.
  const auto conn = sisph::read_particle_dataset_int32(file, "connectivity");
  ASSERT_EQ(conn.size(), un);
  for (std::int64_t g = 0; g < n; ++g) {
    const auto i = static_cast<std::size_t>(g);
    for (int c = 0; c < dim; ++c) {
      EXPECT_EQ(x[i * udim + static_cast<std::size_t>(c)], pos_value(g, c)) << "g=" << g;
      EXPECT_EQ(vel[i * udim + static_cast<std::size_t>(c)], vel_value(g, c)) << "g=" << g;
    }
    EXPECT_EQ(p[i], p_value(g)) << "g=" << g;
    EXPECT_EQ(tag[i], tag_value(g)) << "g=" << g;
    EXPECT_EQ(tag_d[i], static_cast<double>(tag_value(g))) << "g=" << g;
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(cell[i * 2 + static_cast<std::size_t>(c)], cell_value(g, c)) << "g=" << g;
    }
    EXPECT_EQ(gid[i], gid_value(g)) << "g=" << g;
    EXPECT_EQ(conn[i], g);
  }
  const auto header = sisph::read_particle_header(file);
  EXPECT_EQ(header.time, time);
  EXPECT_EQ(header.step, step);
  // The stored types are what the fields were: a double is no int32 and an int32 is no int64.
  EXPECT_THROW(sisph::read_particle_dataset_int32(file, "p"), std::runtime_error);
  EXPECT_THROW(sisph::read_particle_dataset_int64(file, "tag"), std::runtime_error);
  EXPECT_THROW(sisph::read_particle_dataset_int32(file, "gid"), std::runtime_error);
}

/// Writes one output where rank r has counts[r] particles, and checks it on rank 0.
void write_and_check(int dim, const std::vector<int>& counts, double time, long step) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  sisph::test::SharedTempDir dir(comm);
  ParticleWriter writer(comm, dir.path(), dim);
  LocalSet local(dim, first_index(counts, rank), counts[static_cast<std::size_t>(rank)]);
  writer.write(time, step, local.x, local.fields);
  EXPECT_EQ(writer.outputs_written(), 1);
  if (rank == 0) {
    const std::int64_t n = first_index(counts, size_of(comm));
    check_file(dir.path() / "particles_000000.h5", dim, n, time, step);
  }
}

TEST(ParticleWriter, FileNames) {
  EXPECT_EQ(sisph::particle_file_name(0), "particles_000000.h5");
  EXPECT_EQ(sisph::particle_file_name(42), "particles_000042.h5");
  EXPECT_EQ(sisph::particle_file_name(123456), "particles_123456.h5");
}

TEST(ParticleWriter, TwoDimensionalWithAnEmptyRank) {
  // Rank 1 has no particles (on more than one rank); the others have different counts.
  const int size = size_of(MPI_COMM_WORLD);
  std::vector<int> counts;
  for (int r = 0; r < size; ++r) counts.push_back(size > 1 && r == 1 ? 0 : 3 + 2 * r);
  write_and_check(2, counts, 0.125, 42);
}

TEST(ParticleWriter, ThreeDimensionalWithEmptyRankZero) {
  // Rank 0 has none; on one rank the file therefore holds zero particles.
  const int size = size_of(MPI_COMM_WORLD);
  std::vector<int> counts;
  for (int r = 0; r < size; ++r) counts.push_back(r == 0 ? 0 : 4 + 3 * r);
  write_and_check(3, counts, 1.0 / 3.0, 7);
}

TEST(ParticleWriter, ThreeDimensionalManyParticles) {
  // Large enough that MPI-IO actually splits the collective write between ranks.
  const int size = size_of(MPI_COMM_WORLD);
  std::vector<int> counts;
  for (int r = 0; r < size; ++r) counts.push_back(size > 1 && r == size - 1 ? 0 : 20000 + 17 * r);
  write_and_check(3, counts, 2.5e-3, 123456789L);
}

// ---------------------------------------------------------------------------------------------
// A minimal XML reader for the index: elements, attributes, text; skips the declaration, the
// DOCTYPE and comments. It throws on anything malformed (unbalanced or mismatched tags, bad
// attributes, trailing content), which is what the test needs to establish.

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<std::unique_ptr<XmlNode>> children;
  std::string text;

  [[nodiscard]] std::vector<const XmlNode*> all(const std::string& n) const {
    std::vector<const XmlNode*> out;
    for (const auto& c : children) {
      if (c->name == n) out.push_back(c.get());
    }
    return out;
  }
  [[nodiscard]] const XmlNode& one(const std::string& n) const {
    auto v = all(n);
    if (v.size() != 1) {
      throw std::runtime_error("<" + name + "> has " + std::to_string(v.size()) + " <" + n + ">");
    }
    return *v.front();
  }
  [[nodiscard]] std::string attr(const std::string& a) const {
    auto it = attrs.find(a);
    if (it == attrs.end()) throw std::runtime_error("<" + name + "> has no attribute " + a);
    return it->second;
  }
  [[nodiscard]] std::string trimmed_text() const {
    const auto b = text.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return {};
    return text.substr(b, text.find_last_not_of(" \t\r\n") - b + 1);
  }
};

class XmlParser {
 public:
  explicit XmlParser(std::string s) : s_(std::move(s)) {}

  std::unique_ptr<XmlNode> parse() {
    skip_misc();
    auto root = element();
    skip_misc();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML error at offset " + std::to_string(i_) + ": " + what);
  }
  bool starts(const char* p) const { return s_.compare(i_, std::strlen(p), p) == 0; }
  void skip_ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_past(const char* end) {
    const auto j = s_.find(end, i_);
    if (j == std::string::npos) fail(std::string("missing ") + end);
    i_ = j + std::strlen(end);
  }
  /// Declaration, DOCTYPE (with an internal subset in brackets) and comments.
  void skip_misc() {
    for (;;) {
      skip_ws();
      if (starts("<?")) {
        skip_past("?>");
      } else if (starts("<!--")) {
        skip_past("-->");
      } else if (starts("<!DOCTYPE")) {
        const auto gt = s_.find('>', i_);
        const auto br = s_.find('[', i_);
        if (br != std::string::npos && br < gt) {
          i_ = br;
          skip_past("]");
        }
        skip_past(">");
      } else {
        return;
      }
    }
  }
  std::string name() {
    const auto b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == ':' || s_[i_] == '-' || s_[i_] == '.')) {
      ++i_;
    }
    if (i_ == b) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string decode(const std::string& raw) const {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') fail("'<' in text or attribute");
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      static const std::pair<const char*, char> entities[] = {
          {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool found = false;
      for (const auto& [ent, ch] : entities) {
        if (raw.compare(k, std::strlen(ent), ent) == 0) {
          out += ch;
          k += std::strlen(ent) - 1;
          found = true;
          break;
        }
      }
      if (!found) fail("unknown entity");
    }
    return out;
  }
  std::unique_ptr<XmlNode> element() {
    if (!starts("<")) fail("expected '<'");
    ++i_;
    auto node = std::make_unique<XmlNode>();
    node->name = name();
    for (;;) {
      skip_ws();
      if (starts("/>")) {
        i_ += 2;
        return node;
      }
      if (starts(">")) {
        ++i_;
        break;
      }
      const std::string key = name();
      skip_ws();
      if (!starts("=")) fail("expected '=' after attribute " + key);
      ++i_;
      skip_ws();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("unquoted attribute");
      const char q = s_[i_++];
      const auto end = s_.find(q, i_);
      if (end == std::string::npos) fail("unterminated attribute " + key);
      if (!node->attrs.emplace(key, decode(s_.substr(i_, end - i_))).second) {
        fail("duplicate attribute " + key);
      }
      i_ = end + 1;
    }
    for (;;) {
      if (i_ >= s_.size()) fail("unterminated <" + node->name + ">");
      if (starts("</")) {
        i_ += 2;
        if (name() != node->name) fail("mismatched closing tag for <" + node->name + ">");
        skip_ws();
        if (!starts(">")) fail("expected '>'");
        ++i_;
        return node;
      }
      if (starts("<!--")) {
        skip_past("-->");
      } else if (starts("<")) {
        node->children.push_back(element());
      } else {
        const auto lt = s_.find('<', i_);
        if (lt == std::string::npos) fail("unterminated <" + node->name + ">");
        node->text += decode(s_.substr(i_, lt - i_));
        i_ = lt;
      }
    }
  }

  std::string s_;
  std::size_t i_ = 0;
};

std::unique_ptr<XmlNode> parse_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return XmlParser(ss.str()).parse();
}

TEST(XmlParser, RejectsMalformedInput) {
  EXPECT_NO_THROW(XmlParser("<?xml version=\"1.0\"?><!DOCTYPE a []><a x='1'><b/>t</a>").parse());
  EXPECT_THROW(XmlParser("<a><b></a>").parse(), std::runtime_error);
  EXPECT_THROW(XmlParser("<a></b>").parse(), std::runtime_error);
  EXPECT_THROW(XmlParser("<a x=1/>").parse(), std::runtime_error);
  EXPECT_THROW(XmlParser("<a/><b/>").parse(), std::runtime_error);
  EXPECT_THROW(XmlParser("<a>&nbsp;</a>").parse(), std::runtime_error);
}

TEST(ParticleWriter, XdmfIndexListsEveryOutput) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  const int size = size_of(comm);
  sisph::test::SharedTempDir dir(comm);
  const int dim = 2;
  ParticleWriter writer(comm, dir.path(), dim);
  EXPECT_EQ(writer.xdmf_path(), dir.path() / "particles.xmf");

  const std::vector<double> times{0.0, 0.5, 1.0 / 3.0};
  const std::vector<long> steps{0, 10, 27};
  std::vector<std::int64_t> totals;
  for (int k = 0; k < 3; ++k) {
    // The particle count changes between outputs (as with inflow or outflow); the last rank is
    // empty in the second output (with more than one rank: the index lists no empty outputs).
    std::vector<int> counts;
    for (int r = 0; r < size; ++r)
      counts.push_back(k == 1 && size > 1 && r == size - 1 ? 0 : 2 + k + r);
    totals.push_back(first_index(counts, size));
    LocalSet local(dim, first_index(counts, rank), counts[static_cast<std::size_t>(rank)]);
    writer.write(times[static_cast<std::size_t>(k)], steps[static_cast<std::size_t>(k)], local.x,
                 local.fields);
    EXPECT_EQ(writer.outputs_written(), k + 1);
  }
  if (rank != 0) return;

  EXPECT_FALSE(std::filesystem::exists(dir.path() / "particles.xmf.tmp"));
  std::unique_ptr<XmlNode> root;
  ASSERT_NO_THROW(root = parse_file(writer.xdmf_path()));
  ASSERT_EQ(root->name, "Xdmf");
  EXPECT_EQ(root->attr("Version"), "3.0");
  const XmlNode& series = root->one("Domain").one("Grid");
  EXPECT_EQ(series.attr("GridType"), "Collection");
  EXPECT_EQ(series.attr("CollectionType"), "Temporal");
  const auto grids = series.all("Grid");
  ASSERT_EQ(grids.size(), 3U);

  struct Expected {
    std::string name, type, dims, number_type, precision;
  };
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("output " + std::to_string(k));
    const XmlNode& g = *grids[k];
    const std::string file = sisph::particle_file_name(static_cast<int>(k));
    const std::string n = std::to_string(totals[k]);
    EXPECT_EQ(g.attr("GridType"), "Uniform");
    EXPECT_EQ(std::strtod(g.one("Time").attr("Value").c_str(), nullptr), times[k]);
    EXPECT_EQ(g.one("Information").attr("Value"), std::to_string(steps[k]));
    const XmlNode& topo = g.one("Topology");
    EXPECT_EQ(topo.attr("TopologyType"), "Polyvertex");
    EXPECT_EQ(topo.attr("NumberOfElements"), n);
    EXPECT_EQ(topo.attr("NodesPerElement"), "1");
    const XmlNode& citem = topo.one("DataItem");
    EXPECT_EQ(citem.attr("Dimensions"), n);
    EXPECT_EQ(citem.attr("NumberType"), "Int");
    EXPECT_EQ(citem.attr("Precision"), "4");
    EXPECT_EQ(citem.trimmed_text(), file + ":/connectivity");
    const XmlNode& geom = g.one("Geometry");
    EXPECT_EQ(geom.attr("GeometryType"), "XY");
    const XmlNode& gitem = geom.one("DataItem");
    EXPECT_EQ(gitem.attr("Dimensions"), n + " 2");
    EXPECT_EQ(gitem.attr("Format"), "HDF");
    EXPECT_EQ(gitem.attr("NumberType"), "Float");
    EXPECT_EQ(gitem.attr("Precision"), "8");
    EXPECT_EQ(gitem.trimmed_text(), file + ":/position");

    const std::vector<Expected> expected{{"p", "Scalar", n, "Float", "8"},
                                         {"velocity", "Vector", n + " 2", "Float", "8"},
                                         {"tag", "Scalar", n, "Int", "4"},
                                         {"cell", "Vector", n + " 2", "Int", "4"},
                                         {"gid", "Scalar", n, "Int", "8"}};
    const auto attrs = g.all("Attribute");
    ASSERT_EQ(attrs.size(), expected.size());
    for (std::size_t a = 0; a < expected.size(); ++a) {
      const XmlNode& at = *attrs[a];
      EXPECT_EQ(at.attr("Name"), expected[a].name);
      EXPECT_EQ(at.attr("AttributeType"), expected[a].type);
      EXPECT_EQ(at.attr("Center"), "Node");
      const XmlNode& item = at.one("DataItem");
      EXPECT_EQ(item.attr("Dimensions"), expected[a].dims);
      EXPECT_EQ(item.attr("NumberType"), expected[a].number_type);
      EXPECT_EQ(item.attr("Precision"), expected[a].precision);
      EXPECT_EQ(item.trimmed_text(), file + ":/" + expected[a].name);
    }
    // The index and the file it names agree, and the file holds what was written.
    check_file(dir.path() / file, dim, totals[k], times[k], steps[k]);
  }
}

TEST(ParticleWriter, OutputsWithoutParticlesStayOutOfTheIndex) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  sisph::test::SharedTempDir dir(comm);
  ParticleWriter writer(comm, dir.path(), 3);
  LocalSet empty(3, 0, 0);  // every rank empty
  writer.write(0.0, 0, empty.x, empty.fields);
  if (rank == 0) {
    // The file exists with zero-length datasets, and the index is well formed but lists nothing.
    const auto file0 = dir.path() / "particles_000000.h5";
    EXPECT_EQ(sisph::read_particle_dataset_shape(file0, "position"),
              (std::vector<std::size_t>{0, 3}));
    EXPECT_EQ(sisph::read_particle_dataset_shape(file0, "velocity"),
              (std::vector<std::size_t>{0, 3}));
    EXPECT_TRUE(sisph::read_particle_dataset(file0, "p").empty());
    EXPECT_EQ(sisph::read_particle_header(file0).step, 0);
    std::unique_ptr<XmlNode> root;
    ASSERT_NO_THROW(root = parse_file(writer.xdmf_path()));
    EXPECT_TRUE(root->one("Domain").one("Grid").all("Grid").empty());
  }
  LocalSet one(3, rank, 1);  // then one particle per rank
  writer.write(0.25, 5, one.x, one.fields);
  EXPECT_EQ(writer.outputs_written(), 2);
  if (rank != 0) return;
  std::unique_ptr<XmlNode> root;
  ASSERT_NO_THROW(root = parse_file(writer.xdmf_path()));
  const auto grids = root->one("Domain").one("Grid").all("Grid");
  ASSERT_EQ(grids.size(), 1U);
  const XmlNode& g = *grids[0];
  const std::string n = std::to_string(size_of(comm));
  EXPECT_EQ(g.one("Geometry").attr("GeometryType"), "XYZ");
  EXPECT_EQ(g.one("Geometry").one("DataItem").attr("Dimensions"), n + " 3");
  EXPECT_EQ(g.one("Geometry").one("DataItem").trimmed_text(), "particles_000001.h5:/position");
  bool found = false;
  for (const XmlNode* a : g.all("Attribute")) {
    if (a->attr("Name") == "velocity") {
      found = true;
      EXPECT_EQ(a->attr("AttributeType"), "Vector");
      EXPECT_EQ(a->one("DataItem").attr("Dimensions"), n + " 3");
    }
  }
  EXPECT_TRUE(found);
  check_file(dir.path() / "particles_000001.h5", 3, size_of(comm), 0.25, 5);
}

// ---------------------------------------------------------------------------------------------
// Errors: reported on every rank (so no rank is left waiting in a collective), nothing written.

TEST(ParticleWriter, RejectsBadDimension) {
  EXPECT_THROW(ParticleWriter(MPI_COMM_WORLD, "/tmp", 1), std::runtime_error);
  EXPECT_THROW(ParticleWriter(MPI_COMM_WORLD, "/tmp", 4), std::runtime_error);
}

TEST(ParticleWriter, WrongSizeOnOneRankThrowsEverywhere) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  const int size = size_of(comm);
  sisph::test::SharedTempDir dir(comm);
  ParticleWriter writer(comm, dir.path(), 2);
  LocalSet local(2, 3 * rank, 3);
  // The last rank's pressure field is one value short.
  std::vector<OutputField> fields = local.fields;
  if (rank == size - 1) fields[0].data = std::span<const double>(local.p).first(2);
  try {
    writer.write(0.0, 0, local.x, fields);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'p'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rank " + std::to_string(size - 1)), std::string::npos) << msg;
  }
  EXPECT_EQ(writer.outputs_written(), 0);
  // Odd number of position values for dim 2.
  std::span<const double> odd(local.x);
  if (rank == 0) odd = odd.first(odd.size() - 1);
  EXPECT_THROW(writer.write(0.0, 0, odd, local.fields), std::runtime_error);
  // The writer is still usable afterwards.
  writer.write(0.0, 0, local.x, local.fields);
  EXPECT_EQ(writer.outputs_written(), 1);
  if (rank == 0) {
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "particles_000001.h5"));
  }
}

TEST(ParticleWriter, InconsistentFieldListsThrowEverywhere) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  sisph::test::SharedTempDir dir(comm);
  ParticleWriter writer(comm, dir.path(), 2);
  LocalSet local(2, 3 * rank, 3);
  std::vector<OutputField> fields = local.fields;
  // Rank 0 names a field differently: only detectable with more than one rank.
  if (rank == 0) fields[0].name = "pressure";
  if (size_of(comm) > 1) {
    EXPECT_THROW(writer.write(0.0, 0, local.x, fields), std::runtime_error);
  }
  // Bad, reserved and duplicate names are rejected on any rank count.
  fields = local.fields;
  fields[0].name = "a/b";
  EXPECT_THROW(writer.write(0.0, 0, local.x, fields), std::runtime_error);
  fields[0].name = "position";
  EXPECT_THROW(writer.write(0.0, 0, local.x, fields), std::runtime_error);
  fields[0].name = "connectivity";
  EXPECT_THROW(writer.write(0.0, 0, local.x, fields), std::runtime_error);
  fields[0].name = "tag";
  EXPECT_THROW(writer.write(0.0, 0, local.x, fields), std::runtime_error);
  fields = local.fields;
  fields[0].ncomp = 0;
  EXPECT_THROW(writer.write(0.0, 0, local.x, fields), std::runtime_error);
  EXPECT_EQ(writer.outputs_written(), 0);
}

TEST(ParticleWriter, MissingDirectoryThrowsEverywhere) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  sisph::test::SharedTempDir dir(comm);
  ParticleWriter writer(comm, dir.path() / "does_not_exist", 2);
  LocalSet local(2, 0, 1);
  try {
    writer.write(0.0, 0, local.x, local.fields);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist"), std::string::npos) << e.what();
  }
}

TEST(ParticleReader, ErrorsNameTheFileAndDataset) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  sisph::test::SharedTempDir dir(comm);
  {
    ParticleWriter writer(comm, dir.path(), 2);
    LocalSet local(2, 0, 0);
    writer.write(0.0, 0, local.x, local.fields);
  }
  if (rank_of(comm) != 0) return;
  const auto file = dir.path() / "particles_000000.h5";
  try {
    sisph::read_particle_dataset(dir.path() / "nope.h5", "position");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.h5"), std::string::npos) << e.what();
  }
  try {
    sisph::read_particle_dataset(file, "density");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("density"), std::string::npos) << e.what();
  }
  // A file that is not HDF5.
  const auto text = dir.path() / "particles.xmf";
  EXPECT_THROW(sisph::read_particle_header(text), std::runtime_error);
}

}  // namespace

TEST(ParticleWriter, ResumeContinuesNumberingAndIndex) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = rank_of(comm);
  const int size = size_of(comm);
  sisph::test::SharedTempDir dir(comm);
  const int dim = 2;
  std::vector<int> counts;
  for (int r = 0; r < size; ++r) counts.push_back(3 + r);
  LocalSet local(dim, first_index(counts, rank), counts[static_cast<std::size_t>(rank)]);
  {
    ParticleWriter first(comm, dir.path(), dim);
    for (int k = 0; k < 3; ++k) first.write(0.1 * k, 10 * k, local.x, local.fields);
  }
  // A run restarted after its second output: the third file is replaced, the index lists three.
  ParticleWriter writer(comm, dir.path(), dim);
  writer.resume(2);
  EXPECT_EQ(writer.outputs_written(), 2);
  writer.write(0.15, 15, local.x, local.fields);
  EXPECT_EQ(writer.outputs_written(), 3);
  EXPECT_THROW(ParticleWriter(comm, dir.path() / "missing", dim).resume(1), std::runtime_error);
  if (rank != 0) return;
  EXPECT_EQ(sisph::read_particle_header(dir.path() / sisph::particle_file_name(2)).step, 15);
  std::unique_ptr<XmlNode> root;
  ASSERT_NO_THROW(root = parse_file(writer.xdmf_path()));
  const auto grids = root->one("Domain").one("Grid").all("Grid");
  ASSERT_EQ(grids.size(), 3U);
  const std::vector<std::string> steps{"0", "10", "15"};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(grids[k]->one("Information").attr("Value"), steps[k]);
    // Every field of the file is in the index, also for the entries read back.
    EXPECT_EQ(grids[k]->all("Attribute").size(), local.fields.size());
  }
}
