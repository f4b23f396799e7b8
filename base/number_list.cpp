#include "base/number_list.hpp"

#include <charconv>

namespace rookie {

namespace {

constexpr std::size_t MaxNumbers = 100'000;

std::optional<std::uint64_t> number(std::string_view s, std::uint64_t lo, std::uint64_t hi) {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || v < lo || v > hi)
        return std::nullopt;
    return v;
}

}  // namespace

std::optional<std::vector<std::uint64_t>> parse_number_list(std::string_view text, std::uint64_t lo,
                                                            std::uint64_t hi) {
    std::vector<std::uint64_t> out;
    while (true) {
        const std::string_view part = text.substr(0, text.find(','));
        const auto dash = part.find('-');
        const auto a = number(part.substr(0, dash), lo, hi);
        const auto b = dash == std::string_view::npos ? a : number(part.substr(dash + 1), lo, hi);
        if (!a || !b || *b < *a || *b - *a >= MaxNumbers - out.size()) return std::nullopt;
        for (std::uint64_t v = *a; v <= *b; ++v) out.push_back(v);
        if (part.size() == text.size()) return out;
        text.remove_prefix(part.size() + 1);
    }
}

}  // namespace rookie
