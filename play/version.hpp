#pragma once
// rookie's version, from the project's CMake version: `rookie --version` and the UCI `id name`.

#include <string_view>

namespace rookie {

[[nodiscard]] std::string_view version();

}  // namespace rookie
