#include "overrides.hpp"

namespace sisph::config {

Override parse_override(const std::string& text) {
  const auto fail = [&](const std::string& what) -> void {
    throw InputError("--set " + text + ": " + what);
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) fail("expected KEY=VALUE");
  Override ov;
  ov.text = text;
  ov.key = text.substr(0, eq);
  if (ov.key.empty()) fail("expected KEY=VALUE, the KEY is empty");
  std::string_view rest = ov.key;
  while (true) {
    const auto dot = rest.find('.');
    ov.segments.emplace_back(rest.substr(0, dot));
    if (ov.segments.back().empty()) fail("'" + ov.key + "' is not a valid key (empty part)");
    if (dot == std::string_view::npos) break;
    rest.remove_prefix(dot + 1);
  }
  // Walk the schema: every step must exist, and list steps must be indices.
  std::string pattern;
  std::string path;
  for (const auto& seg : ov.segments) {
    const Shape shape = *shape_of(pattern);
    const std::string here = join_path(path, seg);
    switch (shape) {
      case Shape::Map: {
        const auto keys = keys_of(pattern);
        if (std::find(keys.begin(), keys.end(), seg) == keys.end())
          fail(here + ": unknown key" + hint(seg, keys));
        pattern = join_path(pattern, seg);
        break;
      }
      case Shape::List:
      case Shape::Vector:
        if (!all_digits(seg)) fail(here + ": expected a list index (0, 1, ...), got '" + seg + "'");
        pattern = join_path(pattern, "#");
        break;
      case Shape::Scalar:
        fail(path + ": is a single value, it has no entry '" + seg + "'");
    }
    path = here;
  }
  const std::string value = text.substr(eq + 1);
  try {
    ov.value = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    fail("the value '" + value + "' is not valid YAML: " + e.msg);
  }
  return ov;
}

void apply_override(YAML::Node root, const Override& ov, const Reader& r) {
  YAML::Node cur = root;
  std::string pattern;
  std::string path;
  for (std::size_t i = 0; i < ov.segments.size(); ++i) {
    const std::string& seg = ov.segments[i];
    const bool index = all_digits(seg);  // parse_override allowed digits only at list steps
    pattern = join_path(pattern, index ? std::string("#") : seg);
    path = join_path(path, seg);
    const bool last = i + 1 == ov.segments.size();
    if (index) {
      std::size_t idx = 0;
      if (std::from_chars(seg.data(), seg.data() + seg.size(), idx).ec != std::errc{})
        idx = std::numeric_limits<std::size_t>::max();  // too many digits: past any end
      if (idx > cur.size())
        r.fail(YAML::Mark::null_mark(), ov.key,
               "index " + seg + " is past the end of " + std::string(parent_of(path)) +
                   ", which has " + std::to_string(cur.size()) +
                   (cur.size() == 1 ? " entry" : " entries") + " (index " +
                   std::to_string(cur.size()) + " appends one)");
      if (last) {
        cur[idx] = ov.value;
        return;
      }
      YAML::Node child = cur[idx];
      cur.reset(child);
    } else {
      if (last) {
        cur[seg] = ov.value;
        return;
      }
      YAML::Node child = cur[seg];
      cur.reset(child);
    }
    const Shape next = *shape_of(pattern);
    if (next == Shape::Map && !cur.IsMap()) cur = YAML::Node(YAML::NodeType::Map);
    if ((next == Shape::List || next == Shape::Vector) && !cur.IsSequence())
      cur = YAML::Node(YAML::NodeType::Sequence);
  }
}

}  // namespace sisph::config
