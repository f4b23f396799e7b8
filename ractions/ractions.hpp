#pragma once
// The 27 KRK r-actions, in the fixed order of the hand-made strategy.
//
// An r-action has a precondition on the r-state (relations that must hold, relations that must
// not), so its applicability depends on the r-state alone, as the paper requires, and stands
// for every legal white move that satisfies its conditions on the move and on the position
// after it; taking it means playing one of those moves at random. The hand-made strategy
// fires the first r-action that is applicable and has a move. The last r-action, any_move,
// has no condition, so every primitive move stays reachable.
//
// Numbering: the code indexes r-actions from 0. Index k is raction_table()[k], the learner's
// action k (bit k of an applicable mask, a Q-table's action k, the `raction` column of the
// database) and what manual_choice returns. People read them numbered from 1: docs, explain
// and reports print index k as r-action k + 1. (Relations are bits and keep their bit index.)

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "relations/relations.hpp"

namespace rookie::krk {

inline constexpr int RActionCount = 27;

struct RActionInfo {
    std::string_view name;
    std::string_view meaning;  // one line
    std::string_view moves;    // the moves it stands for, exactly
    RState required = 0;       // relations that must hold
    RState excludes = 0;       // relations that must not hold
    // The moves it stands for, on the 8x8 board and on the n x n one (the same function).
    MoveList (*instantiate)(const Position& p, const Analysis& a) = nullptr;
    sized::MoveList (*instantiate_sized)(const sized::Position& p,
                                         const SizedAnalysis& a) = nullptr;

    [[nodiscard]] MoveList moves_of(const Position& p, const Analysis& a) const {
        return instantiate(p, a);
    }
    [[nodiscard]] sized::MoveList moves_of(const sized::Position& p, const SizedAnalysis& a) const {
        return instantiate_sized(p, a);
    }
};

[[nodiscard]] const std::array<RActionInfo, RActionCount>& raction_table();

/// The name of r-action k (its index in raction_table()).
[[nodiscard]] inline std::string_view raction_name(int k) {
    return raction_table()[static_cast<std::size_t>(k)].name;
}

[[nodiscard]] constexpr bool applicable(const RActionInfo& r, RState s) {
    return (s & r.required) == r.required && (s & r.excludes) == 0;
}

/// "can_squeeze, not rook_en_prise" for documentation and explain.
[[nodiscard]] std::string describe_precondition(const RActionInfo& r);

/// The relation and r-action names, in order ("relations: ...; ractions: ..."), and a version
/// hash of everything that defines them (names, definitions, preconditions, move conditions),
/// learn::rspace_names and learn::fingerprint (rl/fingerprint.hpp) as for every domain. A
/// policy learned over another r-space has another hash and is refused.
[[nodiscard]] std::string rspace_names();
[[nodiscard]] std::string rspace_hash();

/// The hand-made strategy's r-action (its index, 0..RActionCount - 1): the first applicable one
/// with at least one move.
template <class P>
[[nodiscard]] int manual_choice(const P& p, const BasicAnalysis<P>& a, RState s);

/// Hashes of earlier texts of this same r-space, which stored policies may carry: the
/// definitions written for 8x8 only, before they were written for any n (same relations and
/// r-actions, the same at n = 8).
[[nodiscard]] const std::vector<std::string>& equivalent_rspace_hashes();

}  // namespace rookie::krk
