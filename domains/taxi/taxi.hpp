#pragma once
// Dietterich's taxi domain, with the rules of Gymnasium's Taxi-v3, and its relational view
// (the paper's section 4.1).
//
// World (classic, Taxi-v3's map; rows from the north, columns from the west):
//     +---------+
//     |R: | : :G|      ranks R (0,0), G (0,4), Y (4,0), B (4,3)
//     | : | : : |      '|' a wall between two cells; the outer frame is the grid's edge
//     | : : : : |
//     | | : | : |
//     |Y| : |B: |
//     +---------+
// The variants: `augmented` adds a row on top (the wall by R and G grows to three rows: the
// paper's figure 7); `modified` is `augmented` with two more walls and a fifth rank (figure 8).
// Primitive actions (Taxi-v3's numbers): 0 south, 1 north, 2 east, 3 west, 4 pickup, 5 dropoff.
// A move into a wall or off the grid leaves the taxi where it is.
// State: taxi row and column, passenger (a rank index, or K = in the taxi, where K is the number
// of ranks) and destination (a rank index): id = ((row C + col) (K + 1) + passenger) K +
// destination, C the number of columns; the classic's ids are exactly Taxi-v3's.
// Start (Taxi-v3's distribution): the taxi on any cell, the passenger at a rank, the
// destination another rank, all uniform (300 starts on the classic map).
// Rewards: -1 a step; +20 for dropping the passenger at the destination (the episode ends, a
// success); -10 for a pickup where the waiting passenger is not, or a dropoff with no passenger
// or off the ranks. A dropoff with the passenger at another rank leaves them there (-1).
// Termination: delivery, or Taxi-v3's limit of 200 steps.
//
// Relational view: everything is relative to the target, the passenger's rank while they wait
// and the destination once they ride. A wall "blocks" the taxi when it stands in the taxi's row
// between the taxi's column and the target's; the nearest such wall is the blocking wall, and
// the rows it covers are the blocked area. Walls hang from the top or the bottom edge, so the
// area has an open end (the side away from the edge it hangs from). The 8 relations and 14
// r-actions are the tables below (`rookie explain --domain taxi --list` prints them).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rl/domain.hpp"
#include "rl/named.hpp"

namespace rookie::taxi {

struct Cell {
    int row = 0, col = 0;
    bool operator==(const Cell&) const = default;
};

/// A wall between columns `col` and `col + 1`, over rows `top` to `bottom` (inclusive).
struct Wall {
    int col = 0, top = 0, bottom = 0;
};

struct Layout {
    std::string name;
    int rows = 5, cols = 5;
    std::vector<Cell> ranks;  // the classic's order: R, G, Y, B
    std::vector<Wall> walls;
    std::string rank_letters;  // one letter per rank, for pictures

    [[nodiscard]] bool wall_east(int row, int col) const;  // a wall, or the edge, east of the cell
    [[nodiscard]] bool wall_west(int row, int col) const;
    /// The index of the rank on `c`, -1 when none.
    [[nodiscard]] int rank_at(Cell c) const;
    /// Taxi-v3's map drawing (with the taxi as 'T' when given).
    [[nodiscard]] std::string picture(std::optional<Cell> taxi = std::nullopt) const;
};

[[nodiscard]] Layout classic();
[[nodiscard]] Layout augmented();
[[nodiscard]] Layout modified();
/// "classic", "augmented" or "modified"; nullopt for anything else.
[[nodiscard]] std::optional<Layout> layout_named(std::string_view name);
[[nodiscard]] const std::vector<std::string_view>& variant_names();

struct State {
    Cell taxi;
    int passenger = 0;  // a rank, or in the taxi (== the layout's rank count)
    int destination = 0;
    bool operator==(const State&) const = default;
};

enum Primitive : int { South, North, East, West, Pickup, Dropoff };
inline constexpr int PrimitiveCount = 6;
[[nodiscard]] std::string_view primitive_name(int action);

enum Relation : int {
    InPickupPosition,
    InDeliveryPosition,
    WithPassenger,
    NextToBorder,
    InCorner,
    InFrontOfGoal,
    InBlockedArea,
    OnBorderOfBlockedArea,
};
inline constexpr int RelationCount = 8;

enum RAction : int {
    EnterBlockedArea,
    ApproachInBlockedArea,
    LeaveBlockedArea,
    MoveTowardOpening,
    RetreatFromTarget,
    RetreatHorizontally,
    RetreatVertically,
    ApproachTarget,
    ApproachHorizontally,
    ApproachVertically,
    PickUpAtEmptyRank,
    PickUp,
    DropOffAtOtherRank,
    DropOff,
};
inline constexpr int RActionCount = 14;

using learn::Named;
[[nodiscard]] const std::array<Named, RelationCount>& relation_table();
[[nodiscard]] const std::array<Named, RActionCount>& raction_table();

[[nodiscard]] std::string rspace_names();
[[nodiscard]] std::string rspace_hash();

class TaxiWorld {
  public:
    using State = taxi::State;
    explicit TaxiWorld(Layout layout);

    [[nodiscard]] const Layout& layout() const { return layout_; }
    [[nodiscard]] int ranks() const { return int(layout_.ranks.size()); }
    [[nodiscard]] int in_taxi() const { return ranks(); }
    [[nodiscard]] static constexpr int max_steps() { return 200; }

    // Relations.
    [[nodiscard]] Cell target(const State& s) const;
    [[nodiscard]] bool holds(Relation r, const State& s) const;
    /// The blocking wall (see the header comment), if any.
    [[nodiscard]] std::optional<Wall> blocking_wall(const State& s) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const;
    /// The primitive actions that instantiate r-action `a` in `s` (empty: not applicable).
    [[nodiscard]] std::vector<int> instantiations(const State& s, int a) const;
    [[nodiscard]] learn::ActionMask applicable(const State& s) const;

    // The learner's Domain concept.
    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::Step<State> step(const State& s, int a, learn::Rng& rng) const;

    // The flat MDP: Taxi-v3's transition, the primitive view and the enumeration.
    [[nodiscard]] learn::Step<State> outcome(const State& s, int action) const;
    [[nodiscard]] int primitive_count() const { return PrimitiveCount; }
    [[nodiscard]] learn::RStateKey state_id(const State& s) const {
        return learn::RStateKey(index_of(s));
    }
    [[nodiscard]] learn::ActionMask primitive_applicable(const State&) const {
        return (learn::ActionMask{1} << PrimitiveCount) - 1;
    }
    [[nodiscard]] learn::Step<State> primitive_step(const State& s, int a, learn::Rng&) const {
        return outcome(s, a);
    }
    [[nodiscard]] int state_count() const {
        return layout_.rows * layout_.cols * (ranks() + 1) * ranks();
    }
    [[nodiscard]] int index_of(const State& s) const {
        return ((s.taxi.row * layout_.cols + s.taxi.col) * (ranks() + 1) + s.passenger) * ranks() +
               s.destination;
    }
    [[nodiscard]] State state_at(int i) const;
    /// The start distribution's states, in index order.
    [[nodiscard]] std::vector<int> starts() const;

  private:
    [[nodiscard]] bool moves(const State& s, int action, Cell& to) const;  // false: blocked
    Layout layout_;
};

}  // namespace rookie::taxi
