#pragma once
// Just enough JSON writing for rookie's --json outputs.

#include <string>
#include <string_view>

namespace rookie {

/// `s` as a JSON string literal, quotes included.
[[nodiscard]] std::string json_string(std::string_view s);

}  // namespace rookie
