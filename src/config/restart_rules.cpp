// restart_change: the scene of a restart against its checkpoint's, key by key through the key
// table (keys.cpp), whose writers give each key's value as scene_to_yaml writes it.
#include "sisph/config/restart_rules.hpp"

#include <array>
#include <sstream>
#include <string_view>

#include "keys.hpp"

namespace sisph {
namespace {

/// The keys (and, ending in '.', the sections) a restart may change.
constexpr auto kMayChange = std::to_array<std::string_view>({
    "name",  // checked on its own: the checkpoint must be the scene's (Recorder::restore)
    "time.",
    "output.",
    "coupling.",
    "domain.imbalance_tolerance",
    "domain.outflow",
    "pressure.rtol",
    "pressure.atol",
    "pressure.max_iterations",
    "pressure.ksp_type",
    "pressure.pc_type",
    "pressure.amg_reuse_steps",
    "pressure.smoother",
});

bool may_change(std::string_view path) {
  for (const std::string_view k : kMayChange)
    if (k.ends_with('.') ? path.starts_with(k) : path == k) return true;
  return false;
}

/// The first line where two texts differ.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return {};
    if (!ga) la = "(nothing)";
    if (!gb) lb = "(nothing)";
    if (!ga || !gb || la != lb) {
      const auto trim = [](const std::string& s) {
        const auto b = s.find_first_not_of(' ');
        return b == std::string::npos ? std::string() : s.substr(b);
      };
      std::ostringstream o;
      o << "'" << trim(la) << "' in the checkpoint's scene, '" << trim(lb) << "' now";
      return o.str();
    }
  }
}

}  // namespace

std::string restart_change(const Scene& written, const Scene& now) {
  for (const auto& e : config::keys()) {
    if (may_change(e.path)) continue;
    if (e.write != nullptr) {
      const std::string a = e.write(written), b = e.write(now);
      if (a != b)
        return std::string(e.path) + ": a restart may not change it (the checkpoint's run has " +
               a + ", the scene now " + b + ")";
    } else if (e.write_block != nullptr) {
      std::ostringstream a, b;
      e.write_block(a, written);
      e.write_block(b, now);
      if (a.str() != b.str())
        return std::string(e.path) + ": a restart may not change it (first difference: " +
               first_difference(a.str(), b.str()) + ")";
    }
  }
  return {};
}

}  // namespace sisph
