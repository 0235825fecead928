// Scene file parsing and checking. The YAML tree is walked by hand rather than through yaml-cpp's
// as<T>() conversions because those accept too much (quoted numbers, "y" for true, 1e3 for an int)
// and their exceptions carry no key path; here every value is read through one Reader that knows
// the dotted path and source position of what it reads, so every error names FILE:LINE: KEY.
//
// The loader in files: text.hpp (key paths, number formatting, hints), choices.hpp (enum names),
// keys.cpp (the key table: schema, defaults, the order scene_to_yaml writes), reader.hpp (Reader
// and MapView), sections.hpp with read_sections.cpp, read_contact.cpp, read_geometry.cpp and
// read_bodies.cpp (the scene section by section), overrides.cpp (`--set`), scene_writer.cpp
// (scene_to_yaml) and this file (documents, the order of the sections, the public entry points).
#include "sisph/config/scene_loader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>

#include "overrides.hpp"
#include "reader.hpp"
#include "sections.hpp"

namespace sisph::config {
namespace {

Scene build_scene(const Reader& r, const Item& root_item, const std::string& source,
                  const std::string& default_name) {
  const MapView root(r, root_item);
  root.allow_schema("");
  Scene s;
  s.source_file = source;
  if (const auto name = root.get("name")) {
    s.name = r.text(*name);
    if (s.name.empty()) r.fail(*name, "must not be empty");
  } else {
    s.name = default_name.empty() ? "scene" : default_name;
  }
  const Item dim = root.need("dimension");
  s.dimension = r.integer(dim, std::numeric_limits<int>::min());
  if (s.dimension != 2 && s.dimension != 3)
    r.fail(dim, "must be 2 or 3, got " + std::to_string(s.dimension));
  read_domain(r, root, s);
  read_fluid(r, root, s);
  read_particles(r, root, s);
  read_time(r, root, s);
  read_pressure(r, root, s);
  read_shifting(r, root, s);
  read_boundary(r, root, s);
  read_coupling(r, root, s);
  read_contact(r, root, s);
  read_output(r, root, s);
  read_geometry(r, root, s);
  read_bodies(r, root, s);
  read_probes(r, root, s);
  return s;
}

class ContentProbe : public YAML::EventHandler {
 public:
  bool content = false;
  YAML::Mark mark;
  void OnDocumentStart(const YAML::Mark& /*m*/) override { content = false; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*m*/, YAML::anchor_t /*a*/) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t /*a*/) override { seen(m); }
  void OnScalar(const YAML::Mark& m, const std::string& /*tag*/, YAML::anchor_t /*a*/,
                const std::string& /*value*/) override {
    seen(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string& /*tag*/, YAML::anchor_t /*a*/,
                       YAML::EmitterStyle::value /*style*/) override {
    seen(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string& /*tag*/, YAML::anchor_t /*a*/,
                  YAML::EmitterStyle::value /*style*/) override {
    seen(m);
  }
  void OnMapEnd() override {}

 private:
  void seen(const YAML::Mark& m) {
    if (!content) mark = m;
    content = true;
  }
};

/// The scene's YAML document, and where a second, non-empty one starts (if there is one).
/// YAML::LoadAll is not used: in yaml-cpp up to 0.8 it never returns on some malformed input (a
/// stray `,` after a document yields empty documents forever; jbeder/yaml-cpp#1040, fixed
/// upstream by #1319, which stops at the first empty document). The documents after the first are
/// scanned the same way here, and stop at the first empty one (a trailing `---` is one).
struct Documents {
  YAML::Node first;
  std::optional<YAML::Mark> second;
};

Documents load_documents(const std::string& text) {
  Documents d;
  d.first = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  ContentProbe probe;
  for (int index = 0; parser.HandleNextDocument(probe) && probe.content; ++index) {
    if (index > 0) {
      d.second = probe.mark;
      break;
    }
  }
  return d;
}

Scene parse_impl(const std::string& text, const std::string& source,
                 const std::string& default_name, const std::vector<std::string>& raw_overrides) {
  std::vector<Override> overrides;
  const Reader r(source, overrides);
  for (const auto& o : raw_overrides) overrides.push_back(parse_override(o));

  Documents docs;
  try {
    docs = load_documents(text);
  } catch (const YAML::Exception& e) {
    std::string msg = source;
    if (!e.mark.is_null())
      msg += ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error at column " +
             std::to_string(e.mark.column + 1) + ": ";
    else
      msg += ": YAML syntax error: ";
    throw InputError(msg + e.msg);
  }
  if (docs.second)
    r.fail(*docs.second, "", "a scene file holds one YAML document, found a second one");
  if (!docs.first || docs.first.IsNull())
    throw InputError(source + ":1: the scene is empty (it needs at least dimension, domain, " +
                     "particles, time and geometry)");
  YAML::Node root = docs.first;
  if (!root.IsMap())
    r.fail(root.Mark(), "", "the scene must be a mapping of keys, got " + describe(root));

  for (const auto& ov : overrides) apply_override(root, ov, r);
  return build_scene(r, Item{root, "", root.Mark()}, source, default_name);
}

}  // namespace
}  // namespace sisph::config

namespace sisph {

Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  return config::parse_impl(yaml_text, source_name,
                            std::filesystem::path(source_name).stem().string(), overrides);
}

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string source = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(source + ": cannot read the scene file: no such file");
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(source + ": cannot read the scene file: not a regular file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(source + ": cannot read the scene file");
  return config::parse_impl(text.str(), source, file.stem().string(), overrides);
}

}  // namespace sisph
