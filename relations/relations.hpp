#pragma once
// The 26 KRK relations over white-to-move positions, and the r-state: the set of those that
// hold, as a 26-bit word (bit i = relation i, in the order of this table).
//
// Relations are domain knowledge: pure functions of the position, written from classical KRK
// strategy (Bratko's advice, Janičić's proven strategy; docs/relations.md). They never look up
// solved values or perfect play. The last seven ("can_...") say that a kind of advice has a
// qualifying move; they make the r-actions' applicability a function of the r-state alone.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "board/move.hpp"
#include "board/position.hpp"
#include "board/sized.hpp"
#include "relations/advice.hpp"

namespace rookie::krk {

enum class Relation : std::uint8_t {
    BkOnEdge,
    BkInCorner,
    WkOnEdge,
    KingsSameEdge,
    KingsOpposition,
    KingsKnight,
    KingsClose,
    RookAttacked,
    RookDefended,
    RookEnPrise,
    RookExposed,
    RookFar,
    RookDivides,
    BkEdgeConfined,
    LPattern,
    RoomLe3,
    RoomLe6,
    WkNearCs,
    BkCramped,
    CanMate,
    CanMateIn2,
    CanSqueeze,
    CanApproach,
    CanKeepRoom,
    CanRookHome,
    CanRookSafe,
};

inline constexpr int RelationCount = 26;

struct RelationInfo {
    Relation relation;
    std::string_view name;        // snake_case, as explain, reports and docs print it
    std::string_view meaning;     // one line
    std::string_view definition;  // exact, in the coordinates of geometry.hpp (L = n - 1)
};

/// The 26 relations in bit order.
[[nodiscard]] const std::array<RelationInfo, RelationCount>& relation_table();

/// An r-state: bit i set when relation i holds.
using RState = std::uint32_t;

[[nodiscard]] constexpr bool holds(RState s, Relation r) {
    return (s >> static_cast<int>(r)) & 1u;
}
[[nodiscard]] constexpr RState bit(Relation r) {
    return RState{1} << static_cast<int>(r);
}

// The moves of each kind of advice, BasicAnalysis and analyse(p), are advice.hpp's.

/// The r-state of a legal white-to-move KRK position.
template <class P>
[[nodiscard]] RState rstate(const P& p, const BasicAnalysis<P>& a);
template <class P>
[[nodiscard]] RState rstate(const P& p) {
    return rstate(p, analyse(p));
}

/// "rook_divides room_le_6 can_squeeze ...": the relations that hold, in table order.
[[nodiscard]] std::string describe_rstate(RState s);

}  // namespace rookie::krk
