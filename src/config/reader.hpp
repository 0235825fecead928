#pragma once
// Reading YAML values with their dotted key path and source position, so that every error names
// FILE:LINE: KEY (or the `--set` that supplied the value). Private to src/config.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "choices.hpp"
#include "keys.hpp"
#include "sisph/core/error.hpp"
#include "sisph/scene/scene.hpp"
#include "text.hpp"

namespace sisph::config {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Ranges of numeric values, with the wording used in messages.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  [[nodiscard]] bool contains(double v) const {
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
  }
  [[nodiscard]] std::string text() const {
    if (hi == kInf) return (lo_open ? "> " : ">= ") + fmt(lo);
    if (lo == -kInf) return (hi_open ? "< " : "<= ") + fmt(hi);
    return std::string("in ") + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) +
           (hi_open ? ")" : "]");
  }
};

inline constexpr Range kPositive{0.0, kInf, true, true};
inline constexpr Range kNonNegative{0.0, kInf, false, true};
inline constexpr Range kUnit{0.0, 1.0, false, false};  // [0, 1]
inline constexpr Range kOpenUnit{0.0, 1.0, true, true};
/// The stability limit of pressure.alpha with consistent operators (docs/method.md, step 5).
inline constexpr double kAlphaLimit = 2.0 / 3.0;
/// Physical bounds of the scene (docs/scene-reference.md): fluid.density [kg/m^3], the magnitude
/// of fluid.gravity [m/s^2] (1e5 g) and the steps of a fixed time.dt to time.end.
inline constexpr double kMaxDensity = 1e6;
inline constexpr double kMaxGravity = 9.81e5;
inline constexpr double kMaxSteps = 1e9;

/// A `--set KEY=VALUE` override, parsed and checked against the key table (overrides.hpp).
struct Override {
  std::string text;  ///< "KEY=VALUE" as given, quoted back in messages
  std::string key;
  std::vector<std::string> segments;
  YAML::Node value;
};

/// A value to read: the YAML node, its dotted path and the position to point at: a scalar's own,
/// else its key's, since yaml-cpp places an empty value at the next token and a block mapping or
/// list at its first entry, while "particles:" is the line the user will look for.
struct Item {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;
};

/// What a node is, for a message: "nothing", "a list", "'abc'", ...
std::string describe(const YAML::Node& n);

/// A scalar the user wrote as a string ("1.0", !!str 1.0) is a string, not a number: YAML says so,
/// and accepting it would hide a quoting mistake in the file.
bool is_string_tagged(const YAML::Node& n);

class Reader {
 public:
  Reader(std::string source, const std::vector<Override>& overrides)
      : source_(std::move(source)), overrides_(overrides) {}

  /// Throws the one InputError for a problem at `path`: attributed to the `--set` that supplied
  /// the value when there is one (its line numbers would point into the override's text), else to
  /// FILE:LINE, naming an override that changed part of the value (`--set domain.max.2=5` making a
  /// 2D vector three long) since the file's text alone would not explain the error.
  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view path,
                         std::string_view what) const;
  [[noreturn]] void fail(const Item& it, std::string_view what) const {
    fail(it.mark, it.path, what);
  }

  [[nodiscard]] double number(const Item& it) const {
    const YAML::Node& n = it.node;
    if (!n.IsScalar() || is_string_tagged(n)) fail(it, "expected a number, got " + describe(n));
    std::string_view s = n.Scalar();
    std::string lowered;
    for (const char c : s) lowered += lower(c);
    if (lowered == ".nan" || lowered == ".inf" || lowered == "-.inf" || lowered == "+.inf")
      fail(it, "expected a finite number, got '" + n.Scalar() + "'");
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars takes no '+'
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(it, "'" + n.Scalar() + "' is out of the range of a double");
    if (ec != std::errc{} || end != s.data() + s.size() || s.empty())
      fail(it, "expected a number, got " + describe(n));
    if (!std::isfinite(v)) fail(it, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }

  [[nodiscard]] double number(const Item& it, const Range& range) const {
    const double v = number(it);
    if (!range.contains(v)) fail(it, "must be " + range.text() + ", got " + fmt(v));
    return v;
  }

  [[nodiscard]] int integer(const Item& it, int min_value) const {
    const YAML::Node& n = it.node;
    if (!n.IsScalar() || is_string_tagged(n)) fail(it, "expected an integer, got " + describe(n));
    std::string_view s = n.Scalar();
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range) fail(it, "'" + n.Scalar() + "' is too large");
    if (ec != std::errc{} || end != s.data() + s.size() || s.empty())
      fail(it, "expected an integer, got " + describe(n));
    if (v < min_value) fail(it, "must be >= " + std::to_string(min_value) + ", got " + n.Scalar());
    return v;
  }

  [[nodiscard]] bool boolean(const Item& it) const {
    const YAML::Node& n = it.node;
    if (n.IsScalar() && !is_string_tagged(n)) {
      std::string s;
      for (const char c : n.Scalar()) s += lower(c);
      // YAML 1.1 spellings too: yaml-cpp and most scene files in the wild use them.
      if (s == "true" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "no" || s == "off") return false;
    }
    fail(it, "expected true or false, got " + describe(n));
  }

  [[nodiscard]] std::string text(const Item& it) const {
    if (!it.node.IsScalar()) fail(it, "expected a string, got " + describe(it.node));
    return it.node.Scalar();
  }

  template <class E, std::size_t N>
  [[nodiscard]] E choice(const Item& it, const std::array<Choice<E>, N>& table) const {
    std::array<std::string_view, N> names{};
    for (std::size_t i = 0; i < N; ++i) names[i] = table[i].name;
    if (!it.node.IsScalar())
      fail(it, "expected one of " + join(names) + ", got " + describe(it.node));
    const std::string& s = it.node.Scalar();
    for (const auto& c : table)
      if (c.name == s) return c.value;
    fail(it, "unknown value '" + s + "'" + hint(s, names));
  }

  /// A list of exactly `dim` numbers; the unused third component of a 2D vector is 0.
  [[nodiscard]] Vec3 vector(const Item& it, int dim) const {
    const YAML::Node& n = it.node;
    const std::string shape = dim == 2 ? "[x, y]" : "[x, y, z]";
    if (!n.IsSequence())
      fail(it, "expected a list of " + std::to_string(dim) + " numbers " + shape + ", got " +
                   describe(n));
    if (n.size() != static_cast<std::size_t>(dim))
      fail(it, "expected " + std::to_string(dim) + " numbers " + shape + " (dimension " +
                   std::to_string(dim) + "), got " + std::to_string(n.size()));
    Vec3 v{0.0, 0.0, 0.0};
    for (int d = 0; d < dim; ++d) v[d] = number(element(it, static_cast<std::size_t>(d)));
    return v;
  }

  [[nodiscard]] std::array<bool, 3> booleans(const Item& it, int dim) const {
    const YAML::Node& n = it.node;
    if (!n.IsSequence() || n.size() != static_cast<std::size_t>(dim))
      fail(it, "expected a list of " + std::to_string(dim) + " booleans (one per axis), got " +
                   (n.IsSequence() ? std::to_string(n.size()) + " values" : describe(n)));
    std::array<bool, 3> v{false, false, false};
    for (int d = 0; d < dim; ++d) v[d] = boolean(element(it, static_cast<std::size_t>(d)));
    return v;
  }

  /// The entries of a list (which may be empty).
  [[nodiscard]] std::vector<Item> list(const Item& it) const {
    if (!it.node.IsSequence()) fail(it, "expected a list, got " + describe(it.node));
    std::vector<Item> items;
    for (std::size_t i = 0; i < it.node.size(); ++i) items.push_back(element(it, i));
    return items;
  }

  [[nodiscard]] static Item element(const Item& it, std::size_t i) {
    const YAML::Node e = it.node[i];
    return Item{e, join_path(it.path, std::to_string(i)), e.IsNull() ? it.mark : e.Mark()};
  }

 private:
  /// The last, most specific override whose key is `path` or an ancestor of it.
  [[nodiscard]] const Override* owner(std::string_view path) const {
    const Override* best = nullptr;
    for (const auto& ov : overrides_) {
      const bool covers =
          path == ov.key ||
          (path.size() > ov.key.size() && path.starts_with(ov.key) && path[ov.key.size()] == '.');
      if (covers && (best == nullptr || ov.key.size() >= best->key.size())) best = &ov;
    }
    return best;
  }

  /// The last override of something inside `path` (not of the whole scene: every key is).
  [[nodiscard]] const Override* changed_part(std::string_view path) const {
    if (path.empty()) return nullptr;
    const Override* last = nullptr;
    for (const auto& ov : overrides_)
      if (ov.key.size() > path.size() && ov.key.starts_with(path) && ov.key[path.size()] == '.')
        last = &ov;
    return last;
  }

  std::string source_;
  const std::vector<Override>& overrides_;
};

/// A mapping's entries with their key positions, checked for non-scalar and duplicate keys (which
/// yaml-cpp accepts silently, keeping the first: a second `spacing:` would be ignored unnoticed).
class MapView {
 public:
  MapView(const Reader& r, Item item) : r_(r), item_(std::move(item)) {
    if (!item_.node.IsMap())
      r_.fail(item_, "expected a mapping of keys, got " + describe(item_.node));
    // By value: yaml-cpp's iterator hands out a temporary pair, a reference into it would dangle.
    for (const auto pair : item_.node) {
      const YAML::Node key = pair.first;
      if (!key.IsScalar()) r_.fail(key.Mark(), item_.path, "a key must be a plain name");
      const std::string& name = key.Scalar();
      for (const auto& e : entries_)
        if (e.key == name)
          r_.fail(
              key.Mark(), join_path(item_.path, name),
              "duplicate key (first given on line " + std::to_string(e.key_mark.line + 1) + ")");
      entries_.push_back(Entry{name, key.Mark(), pair.second});
    }
  }

  /// Every key must be one of `allowed`.
  void allow(std::span<const std::string_view> allowed) const {
    for (const auto& e : entries_)
      if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end())
        r_.fail(e.key_mark, join_path(item_.path, e.key), "unknown key" + hint(e.key, allowed));
  }
  /// Every key must be one the schema lists for this mapping's path pattern.
  void allow_schema(std::string_view pattern) const {
    const auto keys = keys_of(pattern);
    allow(keys);
  }

  /// Keys that exist in the schema but not for this variant (`a 'box' wall`, `a 'front' probe`).
  void restrict_to(std::span<const std::string_view> allowed, const std::string& variant) const {
    for (const auto& e : entries_)
      if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end())
        r_.fail(e.key_mark, join_path(item_.path, e.key),
                "not a key of " + variant + " (it takes: " + join(allowed) + ")");
  }

  [[nodiscard]] std::optional<Item> get(std::string_view key) const {
    for (const auto& e : entries_)
      if (e.key == key)
        return Item{e.value, join_path(item_.path, key),
                    e.value.IsScalar() ? e.value.Mark() : e.key_mark};
    return std::nullopt;
  }
  [[nodiscard]] Item need(std::string_view key) const {
    if (auto it = get(key)) return *it;
    r_.fail(item_.mark, join_path(item_.path, key), "required key missing");
  }

  [[nodiscard]] double number(std::string_view key, double def, const Range& range) const {
    const auto it = get(key);
    return it ? r_.number(*it, range) : def;
  }
  [[nodiscard]] int integer(std::string_view key, int def, int min_value) const {
    const auto it = get(key);
    return it ? r_.integer(*it, min_value) : def;
  }
  [[nodiscard]] bool boolean(std::string_view key, bool def) const {
    const auto it = get(key);
    return it ? r_.boolean(*it) : def;
  }
  template <class E, std::size_t N>
  [[nodiscard]] E choice(std::string_view key, const std::array<Choice<E>, N>& table, E def) const {
    const auto it = get(key);
    return it ? r_.choice(*it, table) : def;
  }

  [[nodiscard]] const Item& item() const { return item_; }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
  };
  const Reader& r_;
  Item item_;
  std::vector<Entry> entries_;
};

/// An optional section: absent means all its defaults.
std::optional<MapView> section(const Reader& r, const MapView& parent, std::string_view key);

/// min < max in every used component; reported at `max_item`.
void check_box(const Reader& r, const Item& max_item, const Vec3& lo, const Vec3& hi, int dim);

/// Every used component of `p` inside the domain; reported at `it`.
void check_inside(const Reader& r, const Item& it, const Vec3& p, const DomainParams& dom, int dim);

}  // namespace sisph::config
