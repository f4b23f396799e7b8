#pragma once
// The grid world of the paper's section 4: go from a start cell to a goal cell.
//
// World: a W x H rectangle of cells (x = column 0..W-1 from the west, y = row 0..H-1 from
// the north), no internal walls.
// Primitive actions: 0 north, 1 south, 2 east, 3 west; a move off the grid leaves the agent
// where it is.
// State: the agent's cell and the goal's cell; state id = agent * (W H) + goal, where a cell is
// numbered y W + x.
// Start: agent and goal drawn uniformly at random, distinct (every one of the (WH)(WH - 1)
// pairs equally likely).
// Reward: -1 a step. Termination: the agent reaches the goal (a success), or the episode limit
// (max(200, 4 (W + H)) steps) stops it.
//
// Relational view (the paper's Prolog definitions):
//   in_goal_position  the agent is on the goal
//   in_corner         the agent is in a corner of the grid and the goal is on neither its row
//                     nor its column
//   r-action 1 reduce_distance    not in_goal_position; a move that decreases the Manhattan
//                                 distance to the goal (index 0 in the code)
//   r-action 2 increase_distance  not in_corner; a move that increases it (index 1)
// The goal is absorbing, so two r-states occur (neither relation, or in_corner) and three
// r-state/r-action pairs.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rl/domain.hpp"
#include "rl/named.hpp"

namespace rookie::grid {

struct Cell {
    int x = 0, y = 0;
    bool operator==(const Cell&) const = default;
};

struct State {
    Cell agent, goal;
    bool operator==(const State&) const = default;
};

enum Relation : int { InGoalPosition = 0, InCorner = 1 };
inline constexpr int RelationCount = 2;
enum RAction : int { ReduceDistance = 0, IncreaseDistance = 1 };
inline constexpr int RActionCount = 2;
inline constexpr int PrimitiveCount = 4;

/// A named, documented unit (relation or r-action), as `explain` and the docs print it.
using learn::Named;
[[nodiscard]] const std::array<Named, RelationCount>& relation_table();
[[nodiscard]] const std::array<Named, RActionCount>& raction_table();
[[nodiscard]] std::string_view primitive_name(int action);

/// The names of the relations and r-actions, and their version hash (stored with a policy).
[[nodiscard]] std::string rspace_names();
[[nodiscard]] std::string rspace_hash();

/// "WxH" to a size; nullopt (with the reason in `error`) unless 1 <= W, H <= 1000 and the grid
/// has at least two cells.
[[nodiscard]] std::optional<std::pair<int, int>> parse_size(std::string_view text,
                                                            std::string& error);

class GridWorld {
  public:
    using State = grid::State;
    GridWorld(int width, int height);

    [[nodiscard]] int width() const { return w_; }
    [[nodiscard]] int height() const { return h_; }
    [[nodiscard]] int cells() const { return w_ * h_; }
    [[nodiscard]] int max_steps() const;

    // The relations, the r-state and the r-actions.
    [[nodiscard]] static int distance(const State& s);  // Manhattan, agent to goal
    [[nodiscard]] bool in_goal_position(const State& s) const { return s.agent == s.goal; }
    [[nodiscard]] bool in_corner(const State& s) const;
    [[nodiscard]] learn::RStateKey rstate(const State& s) const;
    [[nodiscard]] learn::ActionMask applicable(const State& s) const;
    /// The primitive moves that instantiate r-action `a` in `s` (empty: not applicable).
    [[nodiscard]] std::vector<int> instantiations(const State& s, int a) const;

    // The learner's Domain concept.
    [[nodiscard]] int action_count() const { return RActionCount; }
    [[nodiscard]] State start(learn::Rng& rng) const;
    [[nodiscard]] learn::Step<State> step(const State& s, int a, learn::Rng& rng) const;

    // The primitive view (flat Q-learning) and the enumeration (exact evaluation).
    [[nodiscard]] int primitive_count() const { return PrimitiveCount; }
    [[nodiscard]] learn::RStateKey state_id(const State& s) const {
        return learn::RStateKey(s.agent.y * w_ + s.agent.x) * learn::RStateKey(cells()) +
               learn::RStateKey(s.goal.y * w_ + s.goal.x);
    }
    [[nodiscard]] learn::ActionMask primitive_applicable(const State&) const { return 0xF; }
    [[nodiscard]] learn::Step<State> primitive_step(const State& s, int a, learn::Rng&) const {
        return outcome(s, a);
    }
    [[nodiscard]] learn::Step<State> outcome(const State& s, int a) const;
    /// (W H)^2: up to 10^12 on a 1000 x 1000 grid, so 64 bits; the enumeration below (index_of,
    /// state_at, starts) is for grids whose states fit an int, the ones evaluated exactly.
    [[nodiscard]] std::int64_t state_count() const {
        return std::int64_t{cells()} * std::int64_t{cells()};
    }
    [[nodiscard]] int index_of(const State& s) const {
        return (s.agent.y * w_ + s.agent.x) * cells() + s.goal.y * w_ + s.goal.x;
    }
    [[nodiscard]] State state_at(int i) const;
    /// Every start state's index (agent and goal distinct), in index order.
    [[nodiscard]] std::vector<int> starts() const;
    /// The optimal mean steps over the start distribution: the mean Manhattan distance of two
    /// distinct cells, in closed form.
    [[nodiscard]] double optimal_mean_steps() const;

  private:
    int w_, h_;
};

}  // namespace rookie::grid
