#include "domains/taxi/taxi.hpp"

#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "rl/fingerprint.hpp"

namespace rookie::taxi {

// ---------------------------------------------------------------------------------------------
// Layouts

bool Layout::wall_east(int row, int col) const {
    if (col >= cols - 1) return true;
    for (const Wall& w : walls)
        if (w.col == col && w.top <= row && row <= w.bottom) return true;
    return false;
}

bool Layout::wall_west(int row, int col) const {
    return col == 0 || wall_east(row, col - 1);
}

int Layout::rank_at(Cell c) const {
    for (std::size_t i = 0; i < ranks.size(); ++i)
        if (ranks[i] == c) return int(i);
    return -1;
}

std::string Layout::picture(std::optional<Cell> taxi) const {
    std::string out = "+" + std::string(std::size_t(2 * cols - 1), '-') + "+\n";
    for (int r = 0; r < rows; ++r) {
        out += '|';
        for (int c = 0; c < cols; ++c) {
            const int k = rank_at({r, c});
            char cell = k >= 0 ? rank_letters[std::size_t(k)] : ' ';
            if (taxi && *taxi == Cell{r, c}) cell = 'T';
            out += cell;
            out += c == cols - 1 ? '|' : wall_east(r, c) ? '|' : ':';
        }
        out += '\n';
    }
    out += "+" + std::string(std::size_t(2 * cols - 1), '-') + "+\n";
    return out;
}

Layout classic() {
    return {"classic", 5, 5, {{0, 0}, {0, 4}, {4, 0}, {4, 3}}, {{1, 0, 1}, {0, 3, 4}, {2, 3, 4}},
            "RGYB"};
}

Layout augmented() {
    return {"augmented", 6, 5, {{0, 0}, {0, 4}, {5, 0}, {5, 3}}, {{1, 0, 2}, {0, 4, 5}, {2, 4, 5}},
            "RGYB"};
}

Layout modified() {
    Layout l = augmented();
    l.name = "modified";
    // Two more walls between the last two columns, from the top and from the bottom.
    l.walls.push_back({3, 0, 1});
    l.walls.push_back({3, 4, 5});
    l.ranks.push_back({2, 2});
    l.rank_letters += 'M';
    return l;
}

const std::vector<std::string_view>& variant_names() {
    static const std::vector<std::string_view> names{"classic", "augmented", "modified"};
    return names;
}

std::optional<Layout> layout_named(std::string_view name) {
    if (name == "classic") return classic();
    if (name == "augmented") return augmented();
    if (name == "modified") return modified();
    return std::nullopt;
}

std::string_view primitive_name(int action) {
    static constexpr std::array<std::string_view, PrimitiveCount> names{
        "south", "north", "east", "west", "pickup", "dropoff"};
    return names.at(std::size_t(action));
}

// ---------------------------------------------------------------------------------------------
// The relational view's tables

const std::array<Named, RelationCount>& relation_table() {
    static const std::array<Named, RelationCount> table{{
        {"in_pickup_position", "the passenger waits at a rank and the taxi is on it"},
        {"in_delivery_position", "the passenger rides and the taxi is on the destination"},
        {"with_passenger", "the passenger rides in the taxi"},
        {"next_to_border", "the blocking wall stands right beside the taxi"},
        {"in_corner", "the taxi is in a corner of the grid"},
        {"in_front_of_goal", "the taxi is in the target's column, not on the target"},
        {"in_blocked_area",
         "a wall stands in the taxi's row between the taxi's column and the target's"},
        {"on_border_of_blocked_area",
         "in the blocked area, on its last row: one step toward the opening leaves it"},
    }};
    return table;
}

const std::array<Named, RActionCount>& raction_table() {
    static const std::array<Named, RActionCount> table{{
        {"enter_blocked_area", "not in_blocked_area: a move north or south into a blocked area"},
        {"approach_in_blocked_area",
         "in_blocked_area: a move east or west toward the target's column (toward the wall)"},
        {"leave_blocked_area",
         "on_border_of_blocked_area: the move through the open end that leaves every blocked area"},
        {"move_toward_opening",
         "in_blocked_area: a move north or south toward the open end of the blocking wall"},
        {"retreat_from_target",
         "not in_blocked_area: a move that lengthens the Manhattan distance to the target and "
         "does not enter a blocked area"},
        {"retreat_horizontally",
         "not in_blocked_area: a move east or west away from the target's column"},
        {"retreat_vertically",
         "not in_blocked_area: a move north or south away from the target's row that does not "
         "enter a blocked area"},
        {"approach_target",
         "not in_blocked_area: a move that shortens the Manhattan distance to the target and "
         "does not enter a blocked area"},
        {"approach_horizontally",
         "not in_blocked_area: a move east or west toward the target's column"},
        {"approach_vertically",
         "not in_blocked_area: a move north or south toward the target's row that does not "
         "enter a blocked area"},
        {"pick_up_at_empty_rank",
         "without the passenger, on a rank where they do not wait: try a pickup"},
        {"pick_up", "in_pickup_position: pick the passenger up"},
        {"drop_off_at_other_rank",
         "with_passenger on a rank that is not the destination: drop the passenger there"},
        {"drop_off", "in_delivery_position: drop the passenger off"},
    }};
    return table;
}

std::string rspace_names() {
    return learn::rspace_names(relation_table(), raction_table());
}

std::string rspace_hash() {
    return learn::rspace_fingerprint("taxi", relation_table(), raction_table());
}

// ---------------------------------------------------------------------------------------------
// The world

namespace {

// +1: the wall's open end is south (it hangs from the top edge); -1: north.
int opening(const Wall& w, const Layout& l, int row) {
    if (w.top == 0) return +1;
    if (w.bottom == l.rows - 1) return -1;
    return row - w.top < w.bottom - row ? -1 : +1;  // a free-standing wall: the nearer end
}

}  // namespace

TaxiWorld::TaxiWorld(Layout layout) : layout_(std::move(layout)) {
    const Layout& l = layout_;
    if (l.rows < 2 || l.cols < 2 || l.ranks.size() < 2 || l.ranks.size() > 8 ||
        l.rank_letters.size() != l.ranks.size())
        throw std::invalid_argument("taxi layout '" + l.name + "': bad size or ranks");
    for (const Cell& c : l.ranks)
        if (c.row < 0 || c.row >= l.rows || c.col < 0 || c.col >= l.cols ||
            l.rank_at(c) != &c - l.ranks.data())
            throw std::invalid_argument("taxi layout '" + l.name +
                                        "': a rank is off the grid or "
                                        "shared");
    for (const Wall& w : l.walls)
        if (w.col < 0 || w.col >= l.cols - 1 || w.top < 0 || w.bottom >= l.rows ||
            w.top > w.bottom || (w.top == 0 && w.bottom == l.rows - 1))
            throw std::invalid_argument("taxi layout '" + l.name +
                                        "': a wall is off the grid or cuts it in two");
}

Cell TaxiWorld::target(const State& s) const {
    return s.passenger == in_taxi() ? layout_.ranks[std::size_t(s.destination)]
                                    : layout_.ranks[std::size_t(s.passenger)];
}

std::optional<Wall> TaxiWorld::blocking_wall(const State& s) const {
    const Cell t = target(s);
    const int row = s.taxi.row, from = s.taxi.col;
    if (t.col == from) return std::nullopt;
    std::optional<Wall> best;
    for (const Wall& w : layout_.walls) {
        if (row < w.top || row > w.bottom) continue;
        // The wall stands between columns w.col and w.col + 1.
        if (t.col > from ? (from <= w.col && w.col < t.col && (!best || w.col < best->col))
                         : (t.col <= w.col && w.col < from && (!best || w.col > best->col)))
            best = w;
    }
    return best;
}

bool TaxiWorld::holds(Relation r, const State& s) const {
    const Layout& l = layout_;
    switch (r) {
        case InPickupPosition:
            return s.passenger != in_taxi() && s.taxi == l.ranks[std::size_t(s.passenger)];
        case InDeliveryPosition:
            return s.passenger == in_taxi() && s.taxi == l.ranks[std::size_t(s.destination)];
        case WithPassenger:
            return s.passenger == in_taxi();
        case NextToBorder: {
            const auto w = blocking_wall(s);
            return w && (w->col == s.taxi.col || w->col == s.taxi.col - 1);
        }
        case InCorner:
            return (s.taxi.row == 0 || s.taxi.row == l.rows - 1) &&
                   (s.taxi.col == 0 || s.taxi.col == l.cols - 1);
        case InFrontOfGoal: {
            const Cell t = target(s);
            return t.col == s.taxi.col && t.row != s.taxi.row;
        }
        case InBlockedArea:
            return blocking_wall(s).has_value();
        case OnBorderOfBlockedArea: {
            const auto w = blocking_wall(s);
            if (!w) return false;
            return opening(*w, l, s.taxi.row) > 0 ? s.taxi.row == w->bottom : s.taxi.row == w->top;
        }
    }
    return false;
}

learn::RStateKey TaxiWorld::rstate(const State& s) const {
    learn::RStateKey key = 0;
    for (int r = 0; r < RelationCount; ++r)
        if (holds(Relation(r), s)) key |= learn::RStateKey{1} << r;
    return key;
}

bool TaxiWorld::moves(const State& s, int action, Cell& to) const {
    to = s.taxi;
    switch (action) {
        case South:
            ++to.row;
            return to.row < layout_.rows;
        case North:
            --to.row;
            return to.row >= 0;
        case East:
            ++to.col;
            return !layout_.wall_east(s.taxi.row, s.taxi.col);
        case West:
            --to.col;
            return !layout_.wall_west(s.taxi.row, s.taxi.col);
        default:
            return false;
    }
}

std::vector<int> TaxiWorld::instantiations(const State& s, int a) const {
    const int rank = layout_.rank_at(s.taxi);
    const bool riding = s.passenger == in_taxi();
    switch (a) {
        case PickUp:
            return holds(InPickupPosition, s) ? std::vector{int(Pickup)} : std::vector<int>{};
        case DropOff:
            return holds(InDeliveryPosition, s) ? std::vector{int(Dropoff)} : std::vector<int>{};
        case DropOffAtOtherRank:
            return riding && rank >= 0 && rank != s.destination ? std::vector{int(Dropoff)}
                                                                : std::vector<int>{};
        case PickUpAtEmptyRank:
            return !riding && rank >= 0 && rank != s.passenger ? std::vector{int(Pickup)}
                                                               : std::vector<int>{};
        default:
            break;
    }
    const Cell t = target(s);
    const auto wall = blocking_wall(s);
    std::vector<int> out;
    for (int m = South; m <= West; ++m) {
        Cell to;
        if (!moves(s, m, to)) continue;
        const bool horizontal = m == East || m == West;
        const int dh = std::abs(to.col - t.col) - std::abs(s.taxi.col - t.col);
        const int dv = std::abs(to.row - t.row) - std::abs(s.taxi.row - t.row);
        State next = s;
        next.taxi = to;
        bool ok = false;
        if (!wall) {
            const bool enters = !horizontal && blocking_wall(next).has_value();
            switch (a) {
                case ApproachTarget:
                    ok = dh + dv < 0 && !enters;
                    break;
                case RetreatFromTarget:
                    ok = dh + dv > 0 && !enters;
                    break;
                case ApproachHorizontally:
                    ok = horizontal && dh < 0;
                    break;
                case ApproachVertically:
                    ok = !horizontal && dv < 0 && !enters;
                    break;
                case RetreatHorizontally:
                    ok = horizontal && dh > 0;
                    break;
                case RetreatVertically:
                    ok = !horizontal && dv > 0 && !enters;
                    break;
                case EnterBlockedArea:
                    ok = enters;
                    break;
                default:
                    break;
            }
        } else {
            const int dir = opening(*wall, layout_, s.taxi.row);
            const int drow = to.row - s.taxi.row;
            switch (a) {
                case LeaveBlockedArea:
                    ok = !horizontal && drow == dir && !blocking_wall(next).has_value();
                    break;
                case MoveTowardOpening:
                    ok = !horizontal && drow == dir;
                    break;
                case ApproachInBlockedArea:
                    ok = horizontal && dh < 0;
                    break;
                default:
                    break;
            }
        }
        if (ok) out.push_back(m);
    }
    return out;
}

learn::ActionMask TaxiWorld::applicable(const State& s) const {
    return learn::instantiated_actions(*this, s);
}

State TaxiWorld::start(learn::Rng& rng) const {
    State s;
    s.taxi.row = std::uniform_int_distribution<int>(0, layout_.rows - 1)(rng);
    s.taxi.col = std::uniform_int_distribution<int>(0, layout_.cols - 1)(rng);
    s.passenger = std::uniform_int_distribution<int>(0, ranks() - 1)(rng);
    s.destination = std::uniform_int_distribution<int>(0, ranks() - 2)(rng);
    if (s.destination >= s.passenger) ++s.destination;
    return s;
}

learn::Step<State> TaxiWorld::outcome(const State& s, int action) const {
    learn::Step<State> out;
    out.next = s;
    out.reward = -1;
    if (action == Pickup) {
        if (holds(InPickupPosition, s))
            out.next.passenger = in_taxi();
        else
            out.reward = -10;
    } else if (action == Dropoff) {
        const int rank = layout_.rank_at(s.taxi);
        if (s.passenger == in_taxi() && rank == s.destination) {
            out.next.passenger = s.destination;
            out.reward = 20;
            out.done = out.success = true;
        } else if (s.passenger == in_taxi() && rank >= 0) {
            out.next.passenger = rank;
        } else {
            out.reward = -10;
        }
    } else {
        Cell to;
        if (moves(s, action, to)) out.next.taxi = to;
    }
    return out;
}

learn::Step<State> TaxiWorld::step(const State& s, int a, learn::Rng& rng) const {
    const std::vector<int> acts = instantiations(s, a);
    return outcome(s, acts[std::uniform_int_distribution<std::size_t>(0, acts.size() - 1)(rng)]);
}

State TaxiWorld::state_at(int i) const {
    State s;
    s.destination = i % ranks();
    i /= ranks();
    s.passenger = i % (ranks() + 1);
    i /= ranks() + 1;
    s.taxi = {i / layout_.cols, i % layout_.cols};
    return s;
}

std::vector<int> TaxiWorld::starts() const {
    std::vector<int> out;
    for (int i = 0; i < state_count(); ++i) {
        const State s = state_at(i);
        if (s.passenger != in_taxi() && s.passenger != s.destination) out.push_back(i);
    }
    return out;
}

}  // namespace rookie::taxi
