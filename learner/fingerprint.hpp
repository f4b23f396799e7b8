#pragma once
// A version hash of an r-space: FNV-1a (64 bits) over the texts that define its relations and
// r-actions, as 16 hex digits. A policy stores it; a different hash means a different r-space.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace rookie::learn {

inline std::string fingerprint(const std::vector<std::string_view>& texts) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::string_view text : texts) {
        for (char c : text) {
            h ^= static_cast<unsigned char>(c);
            h *= 0x100000001b3ULL;
        }
        h ^= 0xFF;  // a separator, so ("ab", "c") and ("a", "bc") differ
        h *= 0x100000001b3ULL;
    }
    return fmt::format("{:016x}", h);
}

}  // namespace rookie::learn
