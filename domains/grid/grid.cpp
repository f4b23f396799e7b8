#include "domains/grid/grid.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "rl/fingerprint.hpp"

namespace rookie::grid {

namespace {

constexpr std::array<Cell, PrimitiveCount> Delta{{{0, -1}, {0, 1}, {1, 0}, {-1, 0}}};

}  // namespace

const std::array<Named, RelationCount>& relation_table() {
    static const std::array<Named, RelationCount> table{{
        {"in_goal_position", "the agent is on the goal"},
        {"in_corner",
         "the agent is in a corner of the grid and the goal is on neither its row nor its "
         "column"},
    }};
    return table;
}

const std::array<Named, RActionCount>& raction_table() {
    static const std::array<Named, RActionCount> table{{
        {"reduce_distance",
         "not in_goal_position: a move that decreases the Manhattan distance to the goal"},
        {"increase_distance", "not in_corner: a move that increases the Manhattan distance"},
    }};
    return table;
}

std::string_view primitive_name(int action) {
    static constexpr std::array<std::string_view, PrimitiveCount> names{"north", "south", "east",
                                                                        "west"};
    return names.at(std::size_t(action));
}

std::string rspace_names() {
    return learn::rspace_names(relation_table(), raction_table());
}

std::string rspace_hash() {
    return learn::rspace_fingerprint("grid", relation_table(), raction_table());
}

std::optional<std::pair<int, int>> parse_size(std::string_view text, std::string& error) {
    const auto x = text.find('x');
    int w = 0, h = 0;
    auto number = [](std::string_view t, int& out) {
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
        return ec == std::errc{} && end == t.data() + t.size() && !t.empty();
    };
    if (x == std::string_view::npos || !number(text.substr(0, x), w) ||
        !number(text.substr(x + 1), h)) {
        error = fmt::format("grid size '{}' is not WxH (for example 25x20)", text);
        return std::nullopt;
    }
    if (w < 1 || h < 1 || w > 1000 || h > 1000) {
        error = fmt::format("grid size '{}': each side must be 1 to 1000", text);
        return std::nullopt;
    }
    if (w * h < 2) {
        error = fmt::format("grid size '{}' has one cell: start and goal must differ", text);
        return std::nullopt;
    }
    return std::pair{w, h};
}

GridWorld::GridWorld(int width, int height) : w_(width), h_(height) {
    if (width < 1 || height < 1 || width * height < 2)
        throw std::invalid_argument("a grid needs at least two cells");
}

int GridWorld::max_steps() const {
    return std::max(200, 4 * (w_ + h_));
}

int GridWorld::distance(const State& s) {
    return std::abs(s.agent.x - s.goal.x) + std::abs(s.agent.y - s.goal.y);
}

bool GridWorld::in_corner(const State& s) const {
    const bool corner =
        (s.agent.x == 0 || s.agent.x == w_ - 1) && (s.agent.y == 0 || s.agent.y == h_ - 1);
    return corner && s.goal.x != s.agent.x && s.goal.y != s.agent.y;
}

learn::RStateKey GridWorld::rstate(const State& s) const {
    return learn::RStateKey(in_goal_position(s)) << InGoalPosition | learn::RStateKey(in_corner(s))
                                                                         << InCorner;
}

std::vector<int> GridWorld::instantiations(const State& s, int a) const {
    std::vector<int> out;
    if (a == ReduceDistance && in_goal_position(s)) return out;
    if (a == IncreaseDistance && in_corner(s)) return out;
    const int d = distance(s);
    for (int m = 0; m < PrimitiveCount; ++m) {
        const auto next = outcome(s, m);
        const int d2 = next.done ? 0 : distance(next.next);
        if (a == ReduceDistance ? d2 < d : d2 > d) out.push_back(m);
    }
    return out;
}

learn::ActionMask GridWorld::applicable(const State& s) const {
    return learn::instantiated_actions(*this, s);
}

State GridWorld::start(learn::Rng& rng) const {
    std::uniform_int_distribution<int> cell(0, cells() - 1);
    const int a = cell(rng);
    int g = std::uniform_int_distribution<int>(0, cells() - 2)(rng);
    if (g >= a) ++g;
    return {{a % w_, a / w_}, {g % w_, g / w_}};
}

learn::Step<State> GridWorld::outcome(const State& s, int a) const {
    learn::Step<State> out;
    out.reward = -1;
    out.next = s;
    const Cell d = Delta[std::size_t(a)];
    const Cell to{s.agent.x + d.x, s.agent.y + d.y};
    if (to.x >= 0 && to.x < w_ && to.y >= 0 && to.y < h_) out.next.agent = to;
    out.done = out.success = out.next.agent == out.next.goal;
    return out;
}

learn::Step<State> GridWorld::step(const State& s, int a, learn::Rng& rng) const {
    const std::vector<int> moves = instantiations(s, a);
    const int m = moves[std::uniform_int_distribution<std::size_t>(0, moves.size() - 1)(rng)];
    return outcome(s, m);
}

State GridWorld::state_at(int i) const {
    const int agent = i / cells(), goal = i % cells();
    return {{agent % w_, agent / w_}, {goal % w_, goal / w_}};
}

std::vector<int> GridWorld::starts() const {
    std::vector<int> out;
    out.reserve(std::size_t(cells()) * std::size_t(cells() - 1));
    for (int i = 0; i < int(state_count()); ++i)
        if (i / cells() != i % cells()) out.push_back(i);
    return out;
}

double GridWorld::optimal_mean_steps() const {
    // Over ordered pairs of cells, sum |x1 - x2| = H^2 W (W^2 - 1) / 3, and likewise for y;
    // pairs of one cell add 0, so divide by the N (N - 1) distinct pairs.
    const double w = w_, h = h_, n = w * h;
    return (h * h * w * (w * w - 1) / 3 + w * w * h * (h * h - 1) / 3) / (n * (n - 1));
}

}  // namespace rookie::grid
