#pragma once
// Text helpers of the scene loader: key paths, number formatting, near-miss hints and YAML
// quoting. Private to src/config.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "sisph/scene/scene.hpp"

namespace sisph::config {

inline constexpr std::array<const char*, 3> kAxis{"x", "y", "z"};

/// "parent.key", or "key" at the root.
std::string join_path(std::string_view parent, std::string_view key);
/// "a.b" of "a.b.c"; "" of "a".
std::string_view parent_of(std::string_view path);
/// "c" of "a.b.c".
std::string_view last_of(std::string_view path);

/// Shortest decimal form that parses back to the same double (std::to_chars guarantees the
/// round trip), so written scenes reproduce their values bit for bit and read naturally (0.1,
/// not 0.10000000000000001).
std::string fmt(double v);

/// A coordinate for a message: 12 significant digits, so that a computed position (a tank's outer
/// face, min - layers * spacing) reads -0.15, not -0.15000000000000002.
std::string fmt_coordinate(double v);

/// "[x, y]" (dim 2) or "[x, y, z]" in fmt's form.
std::string vec(const Vec3& v, int dim);
/// "[true, false]" of the first `dim` entries.
std::string bools(const std::array<bool, 3>& v, int dim);
const char* yes_no(bool b);

std::string join(std::span<const std::string_view> items);

char lower(char c);

/// Case-insensitive optimal-string-alignment distance: Levenshtein plus adjacent transpositions,
/// since "spcaing" is as likely a typo as "spcing".
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, if it is close enough to be a plausible misspelling (about
/// one edit per three letters; always at least one).
std::optional<std::string_view> closest(std::string_view word,
                                        std::span<const std::string_view> candidates);

/// " (did you mean 'x'?)" for a near miss, else the full list of what is allowed.
std::string hint(std::string_view word, std::span<const std::string_view> candidates);

/// YAML double-quoted string, so any name (quotes, colons, '#', non-ASCII) reads back unchanged.
std::string quote(std::string_view s);

bool all_digits(std::string_view s);

}  // namespace sisph::config
