#pragma once
// The identity of an r-space, stored with every policy: the names of its relations and
// r-actions, and a version hash over the texts that define them. A different hash means a
// different r-space, and a stored policy whose hash is not the current one is refused.
//
// The hash is FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3), over the
// bytes of each text followed by the byte 0xFF, so ("ab", "c") and ("a", "bc") differ; it is
// written as 16 lower-case hex digits. Every domain's hash (KRK's in ractions/, the grid's and
// the taxi's, the flat baselines') is this function of its texts: changing it, or the texts,
// refuses every stored policy.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rookie::learn {

/// FNV-1a over `texts`, each followed by the separator byte 0xFF.
[[nodiscard]] constexpr std::uint64_t fnv1a(std::span<const std::string_view> texts) {
    constexpr std::uint64_t Prime = 0x100000001b3ULL;
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::string_view text : texts) {
        for (char c : text) {
            h ^= static_cast<unsigned char>(c);
            h *= Prime;
        }
        h ^= 0xFF;
        h *= Prime;
    }
    return h;
}

/// The hash as 16 lower-case hex digits, most significant first.
[[nodiscard]] inline std::string hex16(std::uint64_t h) {
    constexpr std::array<char, 16> Digits = {'0', '1', '2', '3', '4', '5', '6', '7',
                                             '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
    std::string out(16, '0');
    for (std::size_t i = 16; i-- > 0; h >>= 4) out[i] = Digits[h & 0xF];
    return out;
}

/// The version hash of the texts that define an r-space, as stored with a policy.
[[nodiscard]] inline std::string fingerprint(const std::vector<std::string_view>& texts) {
    return hex16(fnv1a(texts));
}

/// "relations: a b ...; ractions: x y ..." from two tables of entries with a `name`.
template <class Relations, class RActions>
[[nodiscard]] std::string rspace_names(const Relations& relations, const RActions& ractions) {
    std::string out = "relations:";
    for (const auto& r : relations) out += " " + std::string(r.name);
    out += "; ractions:";
    for (const auto& a : ractions) out += " " + std::string(a.name);
    return out;
}

/// The hash of a domain's name and the name and meaning of every relation and r-action (the
/// grid's and the taxi's identity; KRK hashes its exact definitions instead, see
/// ractions/ractions.hpp).
template <class Relations, class RActions>
[[nodiscard]] std::string rspace_fingerprint(std::string_view domain, const Relations& relations,
                                             const RActions& ractions) {
    std::vector<std::string_view> texts{domain};
    for (const auto& r : relations) texts.insert(texts.end(), {r.name, r.meaning});
    for (const auto& a : ractions) texts.insert(texts.end(), {a.name, a.meaning});
    return fingerprint(texts);
}

}  // namespace rookie::learn
