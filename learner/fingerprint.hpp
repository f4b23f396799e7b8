#pragma once
// The identity of an r-space, stored with every policy: the names of its relations and
// r-actions, and a version hash, FNV-1a (64 bits) over the texts that define them, as 16 hex
// digits. A different hash means a different r-space.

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

/// "relations: a b ...; ractions: x y ..." from two tables of entries with a `name`.
template <class Relations, class RActions>
std::string rspace_names(const Relations& relations, const RActions& ractions) {
    std::string out = "relations:";
    for (const auto& r : relations) out += " " + std::string(r.name);
    out += "; ractions:";
    for (const auto& a : ractions) out += " " + std::string(a.name);
    return out;
}

/// The hash of a domain's name and the name and meaning of every relation and r-action.
template <class Relations, class RActions>
std::string rspace_fingerprint(std::string_view domain, const Relations& relations,
                               const RActions& ractions) {
    std::vector<std::string_view> texts{domain};
    for (const auto& r : relations) texts.insert(texts.end(), {r.name, r.meaning});
    for (const auto& a : ractions) texts.insert(texts.end(), {a.name, a.meaning});
    return fingerprint(texts);
}

}  // namespace rookie::learn
