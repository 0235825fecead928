#include "reader.hpp"

namespace sisph::config {

void Reader::fail(const YAML::Mark& mark, std::string_view path, std::string_view what) const {
  std::string msg;
  const Override* ov = owner(path);
  // A value without a position is in a mapping an override created (`--set contact.friction=0.1`
  // without a contact block): the file has no line for it, the override is the cause.
  if (ov == nullptr && mark.is_null()) ov = changed_part(parent_of(path));
  if (ov != nullptr) {
    msg = "--set " + ov->text + ": ";
  } else {
    msg = source_;
    if (!mark.is_null()) msg += ":" + std::to_string(mark.line + 1);
    msg += ": ";
  }
  if (!path.empty()) {
    msg += path;
    msg += ": ";
  }
  msg += what;
  if (ov == nullptr)
    if (const Override* part = changed_part(path)) msg += " (after --set " + part->text + ")";
  throw InputError(msg);
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (n.Tag() == "!") return "the quoted string '" + n.Scalar() + "'";
  return "'" + n.Scalar() + "'";
}

bool is_string_tagged(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

std::optional<MapView> section(const Reader& r, const MapView& parent, std::string_view key) {
  const auto it = parent.get(key);
  if (!it) return std::nullopt;
  MapView view(r, *it);
  view.allow_schema(join_path(parent.item().path, key));
  return view;
}

/// min < max in every used component; reported at `max_item`.
void check_box(const Reader& r, const Item& max_item, const Vec3& lo, const Vec3& hi, int dim) {
  for (int d = 0; d < dim; ++d)
    if (!(lo[d] < hi[d]))
      r.fail(max_item, std::string(kAxis[d]) + " = " + fmt(hi[d]) + " is not greater than min " +
                           kAxis[d] + " = " + fmt(lo[d]) +
                           " (a box needs min < max in every axis)");
}

void check_inside(const Reader& r, const Item& it, const Vec3& p, const DomainParams& dom,
                  int dim) {
  for (int d = 0; d < dim; ++d)
    if (p[d] < dom.lo[d] || p[d] > dom.hi[d])
      r.fail(it, std::string(kAxis[d]) + " = " + fmt_coordinate(p[d]) +
                     " lies outside the domain, whose " + kAxis[d] + " range is [" +
                     fmt(dom.lo[d]) + ", " + fmt(dom.hi[d]) + "]");
}

}  // namespace sisph::config
