#pragma once
// JSON output: every --json, and the report's data, is built as a nlohmann::json value and
// written by print_json. Strings read from anywhere (the database, FENs, names) are escaped by
// the library, and bytes that are not UTF-8 become U+FFFD, so the output is always valid JSON
// and valid UTF-8.

#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace rookie {

using Json = nlohmann::ordered_json;  // keys in the order they are set, as the docs list them

/// The document on one line, invalid UTF-8 replaced by U+FFFD.
[[nodiscard]] std::string dump_json(const Json& j);

/// Writes dump_json(j) and a newline to stdout.
void print_json(const Json& j);

/// A number, or null where it is not finite (JSON has no NaN or infinity).
[[nodiscard]] inline Json finite_or_null(double x) {
    return std::isfinite(x) ? Json(x) : Json(nullptr);
}
template <class T>
[[nodiscard]] Json value_or_null(const std::optional<T>& x) {
    return x ? Json(*x) : Json(nullptr);
}

}  // namespace rookie
