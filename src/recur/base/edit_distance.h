#pragma once
// "Did you mean" support (ninja's SpellcheckNode habit).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace recur {

size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `name` if it is close enough to be a plausible typo.
std::optional<std::string> closest_match(std::string_view name,
                                         const std::vector<std::string>& candidates);

/// " (did you mean \"x\"?)" or "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace recur
