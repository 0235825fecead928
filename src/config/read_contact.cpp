// contact: the materials of bodies and walls, the friction and restitution of their pairs, and
// the contact stage's parameters; and the `material` key of a body or a wall.
#include "sections.hpp"

namespace sisph::config {
namespace {

/// Poisson's ratio of a stable isotropic material.
constexpr Range kPoissonRatio{-1.0, 0.5, true, false};
/// (0, 1]: a coefficient of restitution (0, perfectly plastic, excluded) and the sub-step fraction.
constexpr Range kFraction{0.0, 1.0, true, false};

std::vector<std::string_view> material_names(const ContactSpec& c) {
  std::vector<std::string_view> names;
  for (const auto& m : c.materials) names.emplace_back(m.name);
  return names;
}

/// The name at `it`, which must be one of contact.materials.
std::string known_material(const Reader& r, const Item& it, const ContactSpec& c) {
  std::string name = r.text(it);
  const auto names = material_names(c);
  if (std::find(names.begin(), names.end(), name) == names.end())
    r.fail(it, "unknown contact material '" + name + "'" + hint(name, names));
  return name;
}

void read_materials(const Reader& r, const MapView& m, ContactSpec& c) {
  const Item list = m.need("materials");
  std::vector<std::string> paths;  // where each name was first given, for the duplicate message
  for (const Item& it : r.list(list)) {
    const MapView mm(r, it);
    mm.allow_schema("contact.materials.#");
    ContactMaterialSpec mat;
    const Item name = mm.need("name");
    mat.name = r.text(name);
    if (mat.name.empty()) r.fail(name, "must not be empty");
    for (std::size_t i = 0; i < c.materials.size(); ++i)
      if (c.materials[i].name == mat.name)
        r.fail(name, "duplicate contact material name '" + mat.name + "' (already used by " +
                         paths[i] + ")");
    mat.youngs_modulus = r.number(mm.need("youngs_modulus"), kPositive);
    mat.poisson_ratio = r.number(mm.need("poisson_ratio"), kPoissonRatio);
    c.materials.push_back(mat);
    paths.push_back(it.path);
  }
  if (c.materials.empty()) r.fail(list, "at least one contact material is required");
}

void read_pairs(const Reader& r, const MapView& m, ContactSpec& c) {
  const auto list = m.get("pairs");
  if (!list) return;
  std::vector<std::string> paths;
  for (const Item& it : r.list(*list)) {
    const MapView pm(r, it);
    pm.allow_schema("contact.pairs.#");
    ContactPairSpec pair;
    const Item names = pm.need("materials");
    const auto ends = r.list(names);
    if (ends.size() != 2)
      r.fail(names, "expected 2 material names [a, b], got " + std::to_string(ends.size()));
    pair.materials = {known_material(r, ends[0], c), known_material(r, ends[1], c)};
    for (std::size_t i = 0; i < c.pairs.size(); ++i) {
      const auto& o = c.pairs[i].materials;
      const bool same = (o[0] == pair.materials[0] && o[1] == pair.materials[1]) ||
                        (o[0] == pair.materials[1] && o[1] == pair.materials[0]);
      if (same)
        r.fail(names, "duplicate pair of '" + pair.materials[0] + "' and '" + pair.materials[1] +
                          "' (already given by " + paths[i] + ")");
    }
    pair.friction = pm.number("friction", c.friction, kNonNegative);
    pair.restitution = pm.number("restitution", c.restitution, kFraction);
    c.pairs.push_back(pair);
    paths.push_back(it.path);
  }
}

}  // namespace

void read_contact(const Reader& r, const MapView& root, Scene& s) {
  s.contact = ContactSpec{};
  const auto m = section(r, root, "contact");
  if (!m) return;
  ContactSpec& c = s.contact;
  c.enabled = true;
  read_materials(r, *m, c);
  const auto def = m->get("default_material");
  c.default_material = def ? known_material(r, *def, c) : c.materials.front().name;
  // Before the pairs, whose defaults they are.
  c.friction = m->number("friction", c.friction, kNonNegative);
  c.restitution = m->number("restitution", c.restitution, kFraction);
  read_pairs(r, *m, c);
  c.probe_spacing = m->number("probe_spacing", c.probe_spacing, kNonNegative);
  c.edge_radius = m->number("edge_radius", c.edge_radius, kNonNegative);
  c.substep_fraction = m->number("substep_fraction", c.substep_fraction, kFraction);
  c.penetration_limit = m->number("penetration_limit", c.penetration_limit, kPositive);
  c.gap_width = m->number("gap_width", c.gap_width, kNonNegative);
}

std::string read_material(const Reader& r, const MapView& m, const Scene& s) {
  const auto it = m.get("material");
  if (!it) return {};
  if (!s.contact.enabled)
    r.fail(*it, "contact is not enabled: a material needs a 'contact' block listing it");
  return known_material(r, *it, s.contact);
}

}  // namespace sisph::config
