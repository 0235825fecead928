// docs/scene-reference.md against the loader's key table (sisph::scene_keys): every key of the
// table is documented, every documented key is in the table, and the documented default agrees
// with the table's (required, a value, or a default described in words). The reference's tables
// are found under headings naming a key path in backticks (`domain`, `geometry.walls`; a list's
// heading stands for its entries) or "Top level"; the columns "key" and "default" are read.
#include <gtest/gtest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "sisph/config/scene_keys.hpp"

namespace sisph {
namespace {

const std::filesystem::path kReference =
    std::filesystem::path(SISPH_SOURCE_DIR) / "docs" / "scene-reference.md";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string without_backticks(const std::string& s) {
  std::string out;
  for (const char c : s)
    if (c != '`') out += c;
  return trim(out);
}

/// The cells of a table row "| a | b |" (a `\|` inside a cell is not a separator).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return out;
}

/// The first `...` of a heading, or "" for "Top level", or nothing.
std::optional<std::string> heading_path(const std::string& line) {
  const auto a = line.find('`');
  if (a == std::string::npos)
    return line.find("Top level") != std::string::npos ? std::optional<std::string>("")
                                                       : std::nullopt;
  const auto b = line.find('`', a + 1);
  return line.substr(a + 1, b - a - 1);
}

std::optional<double> number(const std::string& s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

struct Documented {
  std::string def;  ///< the default cell
  int line = 0;
};

/// Every documented key path (`#` for list entries) with its default cell.
std::map<std::string, Documented> documented_keys(const std::map<std::string, SceneKey>& table) {
  std::ifstream in(kReference);
  EXPECT_TRUE(in) << "cannot read " << kReference;
  std::map<std::string, Documented> out;
  std::optional<std::string> prefix;
  int key_col = -1;
  int default_col = -1;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.starts_with("#")) {
      prefix = heading_path(line);
      if (prefix && table.contains(*prefix + ".#")) *prefix += ".#";
      key_col = default_col = -1;
      continue;
    }
    if (!line.starts_with("|") || !prefix) {
      if (!line.starts_with("|")) key_col = default_col = -1;
      continue;
    }
    const auto c = cells(line);
    if (key_col < 0) {  // the header row
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i] == "key") key_col = static_cast<int>(i);
        if (c[i] == "default") default_col = static_cast<int>(i);
      }
      EXPECT_GE(key_col, 0) << kReference << ":" << n << ": a table without a 'key' column";
      EXPECT_GE(default_col, 0) << kReference << ":" << n << ": a table without 'default'";
      continue;
    }
    if (line.starts_with("|---") || key_col < 0 || default_col < 0) continue;
    if (static_cast<int>(c.size()) <= std::max(key_col, default_col)) {
      ADD_FAILURE() << kReference << ":" << n << ": a row with too few cells";
      continue;
    }
    const std::string key = without_backticks(c[static_cast<std::size_t>(key_col)]);
    if (key.empty()) continue;  // a type without keys of its own (a `fixed` motion)
    const std::string path = prefix->empty() ? key : *prefix + "." + key;
    const Documented d{c[static_cast<std::size_t>(default_col)], n};
    const auto [it, fresh] = out.emplace(path, d);
    if (!fresh) {
      EXPECT_EQ(without_backticks(it->second.def), without_backticks(d.def))
          << path << " is documented on lines " << it->second.line << " and " << n
          << " with different defaults";
    }
  }
  return out;
}

std::map<std::string, SceneKey> table_keys() {
  std::map<std::string, SceneKey> out;
  for (const auto& k : scene_keys()) out.emplace(k.path, k);
  return out;
}

bool documented_in_table(const std::string& path) { return !path.empty() && !path.ends_with("#"); }

TEST(SceneReference, DocumentsEveryKeyOfTheTable) {
  const auto table = table_keys();
  const auto docs = documented_keys(table);
  for (const auto& [path, key] : table) {
    if (!documented_in_table(path)) continue;
    EXPECT_TRUE(docs.contains(path))
        << "'" << path << "' is a scene key but " << kReference.string() << " does not list it";
  }
}

TEST(SceneReference, DocumentsNoKeyTheTableLacks) {
  const auto table = table_keys();
  for (const auto& [path, d] : documented_keys(table)) {
    EXPECT_TRUE(table.contains(path))
        << kReference.string() << ":" << d.line << ": '" << path << "' is not a scene key";
  }
}

TEST(SceneReference, DefaultsAgreeWithTheTable) {
  const auto table = table_keys();
  for (const auto& [path, d] : documented_keys(table)) {
    const auto it = table.find(path);
    if (it == table.end()) continue;
    const SceneKey& key = it->second;
    const std::string def = without_backticks(d.def);
    const bool says_required = def.find("required") != std::string::npos;
    const std::string where = kReference.string() + ":" + std::to_string(d.line) + ": " + path;
    switch (key.def) {
      case SceneKey::Default::Required:
        EXPECT_TRUE(says_required) << where << ": required, documented default '" << d.def << "'";
        break;
      case SceneKey::Default::None:
        EXPECT_FALSE(says_required) << where << ": optional, documented as required";
        break;
      case SceneKey::Default::Described:
        EXPECT_FALSE(says_required) << where << ": optional, documented as required";
        EXPECT_FALSE(def.empty()) << where << ": its default is not described";
        break;
      case SceneKey::Default::Value: {
        const auto a = number(def);
        const auto b = number(key.value);
        const bool same = def == key.value || (a && b && *a == *b);
        EXPECT_TRUE(same) << where << ": documented default '" << d.def << "', the loader's '"
                          << key.value << "'";
        break;
      }
    }
  }
}

TEST(SceneReference, TableDefaultsAreThoseOfADefaultScene) {
  // A few spot checks that the table reads the struct initialisers (scene.hpp).
  const auto table = table_keys();
  EXPECT_EQ(table.at("fluid.density").value, "1000");
  EXPECT_EQ(table.at("pressure.ksp_type").value, "default");
  EXPECT_EQ(table.at("geometry.walls.#.layers").value, "3");
  EXPECT_EQ(table.at("bodies.#.axis").value, "[0, 0, 1]");
  EXPECT_EQ(table.at("particles.spacing").def, SceneKey::Default::Required);
}

}  // namespace
}  // namespace sisph
