#pragma once
// The names of an enumeration's values, written once as a table of {value, name} rows: the
// name of a value, the value of a name, and every name in the table's order (for help texts
// and CLI11's IsMember). One table a type, so the three can never disagree.
//
//   constexpr EnumName<Colour> ColourNames[] = {{Colour::Red, "red"}, {Colour::Blue, "blue"}};
//   name_of(ColourNames, Colour::Blue) == "blue";  value_of(ColourNames, "red") == Colour::Red

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rookie {

template <class Enum>
struct EnumName {
    Enum value;
    std::string_view name;
};

/// The name of `value`; empty when the table lacks it.
template <class Enum, std::size_t N>
[[nodiscard]] constexpr std::string_view name_of(const EnumName<Enum> (&table)[N], Enum value) {
    for (const auto& row : table)
        if (row.value == value) return row.name;
    return {};
}

/// The value named `name`; nullopt when no row has that name.
template <class Enum, std::size_t N>
[[nodiscard]] constexpr std::optional<Enum> value_of(const EnumName<Enum> (&table)[N],
                                                     std::string_view name) {
    for (const auto& row : table)
        if (row.name == name) return row.value;
    return std::nullopt;
}

/// Every name, in the table's order.
template <class Enum, std::size_t N>
[[nodiscard]] std::vector<std::string> names_of(const EnumName<Enum> (&table)[N]) {
    std::vector<std::string> out;
    for (const auto& row : table) out.emplace_back(row.name);
    return out;
}

}  // namespace rookie
