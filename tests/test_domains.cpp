// The grid world and the taxi: their worlds against Taxi-v3's rules and the known optima, the
// relations against independent references, learning, transfer and policy iteration.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <set>

#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "learner/chain.hpp"
#include "learner/flat.hpp"
#include "learner/policy_iteration.hpp"
#include "learner/train.hpp"
#include "tests/run_command.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;
using rookie::testing::rookie_binary;
using rookie::testing::run_command;

namespace {

// The greedy policy of q among the pairs it tried (as `rookie eval` plays it).
template <class World>
auto greedy_moves(const World& w, const learn::QTable& q) {
    return [&w, &q](const typename World::State& s) {
        const learn::ActionMask mask = w.applicable(s);
        if (!mask) return std::vector<int>{};
        return w.instantiations(s, q.greedy_known(w.rstate(s), mask));
    };
}

learn::LearnerSettings small_settings(int max_steps) {
    learn::LearnerSettings set;  // the paper's: alpha 0.1, epsilon 0.1, lambda 0.9, Q0 = 0
    set.gamma = 0.99;
    set.max_steps = max_steps;
    return set;
}

// Taxi-v3's map, as Gymnasium writes it: a move east from (r, c) is allowed when the character
// right of the cell is ':'.
const std::vector<std::string> TaxiMap = {
    "+---------+", "|R: | : :G|", "| : | : : |", "| : : : : |",
    "| | : | : |", "|Y| : |B: |", "+---------+",
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Grid

TEST_CASE("grid: the closed-form optimum equals breadth-first search on the flat MDP", "[grid]") {
    for (auto [w, h] : {std::pair{5, 5}, {3, 7}, {1, 4}, {8, 6}, {2, 1}}) {
        const grid::GridWorld g(w, h);
        const auto steps = learn::shortest_steps(g, grid::PrimitiveCount);
        double sum = 0;
        const auto starts = g.starts();
        for (int s : starts) sum += steps[std::size_t(s)];
        CAPTURE(w, h);
        REQUIRE(starts.size() == std::size_t(w * h * (w * h - 1)));
        REQUIRE(sum / double(starts.size()) == Approx(g.optimal_mean_steps()).epsilon(1e-12));
    }
    REQUIRE(grid::GridWorld(5, 5).optimal_mean_steps() == Approx(10.0 / 3));
    REQUIRE(grid::GridWorld(25, 20).optimal_mean_steps() == Approx(15.0));
}

TEST_CASE("grid: the relations and r-actions are the paper's Prolog definitions", "[grid]") {
    for (auto [w, h] : {std::pair{5, 5}, {4, 3}, {1, 5}}) {
        const grid::GridWorld g(w, h);
        std::set<std::pair<learn::RStateKey, int>> pairs;
        std::set<learn::RStateKey> rstates;
        for (int i = 0; i < g.state_count(); ++i) {
            const grid::State s = g.state_at(i);
            REQUIRE(g.index_of(s) == i);
            const bool corner =
                (s.agent.x == 0 || s.agent.x == w - 1) && (s.agent.y == 0 || s.agent.y == h - 1);
            REQUIRE(g.in_goal_position(s) == (s.agent == s.goal));
            REQUIRE(g.in_corner(s) == (corner && s.goal.x != s.agent.x && s.goal.y != s.agent.y));
            // r_action(1): not in the goal, a move that decreases the distance; r_action(2): not
            // in a corner, a move that increases it.
            for (int a = 0; a < grid::RActionCount; ++a) {
                std::vector<int> expected;
                for (int m = 0; m < grid::PrimitiveCount; ++m) {
                    const auto next = g.outcome(s, m).next;
                    const int d1 = grid::GridWorld::distance(s),
                              d2 = grid::GridWorld::distance(next);
                    if (a == 0 && !g.in_goal_position(s) && d1 > d2) expected.push_back(m);
                    if (a == 1 && !g.in_corner(s) && d1 < d2) expected.push_back(m);
                }
                REQUIRE(g.instantiations(s, a) == expected);
            }
            if (s.agent == s.goal) continue;  // absorbing
            rstates.insert(g.rstate(s));
            for (int a = 0; a < grid::RActionCount; ++a)
                if (g.applicable(s) >> a & 1) pairs.insert({g.rstate(s), a});
        }
        CAPTURE(w, h);
        if (w > 1 && h > 1) {
            REQUIRE(rstates.size() == 2);
            REQUIRE(pairs.size() == 3);
        }
    }
}

TEST_CASE("grid: the exact evaluation of a random walk matches its closed form", "[grid]") {
    // On a 2 x 1 grid a uniformly random move reaches the goal with probability 1/4 a step:
    // E[min(T, H)] = 4 (1 - (3/4)^H), P(T <= H) = 1 - (3/4)^H.
    const grid::GridWorld g(2, 1);
    const auto all = [](const grid::State&) { return std::vector<int>{0, 1, 2, 3}; };
    for (int horizon : {1, 5, 200}) {
        const auto r = learn::evaluate_chain(g, all, g.starts(), horizon);
        CAPTURE(horizon);
        REQUIRE(r.mean_steps == Approx(4 * (1 - std::pow(0.75, horizon))));
        REQUIRE(r.success_rate == Approx(1 - std::pow(0.75, horizon)));
    }
}

TEST_CASE("grid: a policy learned on 5x5 in 20 episodes is optimal on any rectangle", "[grid]") {
    // 35 seeds; one in SanitizedStride under the sanitizers.
    for (std::uint64_t seed = 1; seed <= 35; seed += testing::SanitizedStride) {
        grid::GridWorld g(5, 5);
        learn::QTable q;
        learn::Rng rng(seed);
        learn::train(g, q, small_settings(g.max_steps()), rng, 0, 20);
        CAPTURE(seed);
        REQUIRE(q.rstates() == 2);
        // What learning decided (the untried fallback, reduce, would be optimal too): both
        // r-actions were tried where both apply, and reduce is the better.
        const grid::State open{{2, 2}, {0, 4}};
        const auto rs = g.rstate(open);
        REQUIRE(q.entry(rs, grid::IncreaseDistance).visits > 0);
        REQUIRE(q.value(rs, grid::ReduceDistance) > q.value(rs, grid::IncreaseDistance));
        for (auto [w, h] : {std::pair{5, 5}, {25, 20}, {7, 3}, {1, 9}}) {
            const grid::GridWorld big(w, h);
            const auto r =
                learn::evaluate_chain(big, greedy_moves(big, q), big.starts(), big.max_steps());
            CAPTURE(w, h);
            REQUIRE(r.success_rate == Approx(1.0));
            REQUIRE(r.mean_steps == Approx(big.optimal_mean_steps()));
        }
    }
}

TEST_CASE("grid: size parsing names what is wrong", "[grid]") {
    std::string error;
    REQUIRE(grid::parse_size("25x20", error) == std::pair{25, 20});
    for (const char* bad : {"", "5", "x5", "5x", "5x5x5", "-1x5", "0x5", "5x1001", "1x1", "5 x5"}) {
        CAPTURE(bad);
        error.clear();
        REQUIRE_FALSE(grid::parse_size(bad, error));
        REQUIRE_THAT(error, Catch::Contains(std::string("'") + bad + "'"));
    }
}

// ---------------------------------------------------------------------------------------------
// Taxi: the world against Taxi-v3

TEST_CASE("taxi: state ids are Taxi-v3's encoding and decode back", "[taxi]") {
    const taxi::TaxiWorld w(taxi::classic());
    REQUIRE(w.state_count() == 500);
    for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 5; ++col)
            for (int p = 0; p < 5; ++p)
                for (int d = 0; d < 4; ++d) {
                    const int id = ((row * 5 + col) * 5 + p) * 4 + d;
                    const taxi::State s{{row, col}, p, d};
                    REQUIRE(w.index_of(s) == id);
                    REQUIRE(w.state_at(id) == s);
                    REQUIRE(w.state_id(s) == learn::RStateKey(id));
                }
    for (const auto& name : taxi::variant_names()) {
        const taxi::TaxiWorld v(*taxi::layout_named(name));
        for (int i = 0; i < v.state_count(); ++i) REQUIRE(v.index_of(v.state_at(i)) == i);
    }
}

TEST_CASE("taxi: moves follow Taxi-v3's map and never cross a wall", "[taxi]") {
    const taxi::TaxiWorld w(taxi::classic());
    REQUIRE(w.layout().picture() == [] {
        std::string s;
        for (const auto& line : TaxiMap) s += line + "\n";
        return s;
    }());
    for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 5; ++col) {
            const taxi::State s{{row, col}, 0, 1};
            const auto at = [&](int a) { return w.outcome(s, a).next.taxi; };
            const auto& line = TaxiMap[std::size_t(row + 1)];
            CAPTURE(row, col);
            REQUIRE(at(taxi::South) == taxi::Cell{std::min(row + 1, 4), col});
            REQUIRE(at(taxi::North) == taxi::Cell{std::max(row - 1, 0), col});
            REQUIRE(at(taxi::East) ==
                    taxi::Cell{row, line[std::size_t(2 * col + 2)] == ':' ? col + 1 : col});
            REQUIRE(at(taxi::West) ==
                    taxi::Cell{row, line[std::size_t(2 * col)] == ':' ? col - 1 : col});
            for (int a = 0; a < 4; ++a) {
                REQUIRE(w.outcome(s, a).reward == -1);
                REQUIRE_FALSE(w.outcome(s, a).done);
            }
        }
}

TEST_CASE("taxi: pickup and dropoff rewards are Taxi-v3's", "[taxi]") {
    const taxi::TaxiWorld w(taxi::classic());
    const int in_taxi = w.in_taxi();
    // Legal pickup at the passenger's rank (Y = (4, 0)); illegal anywhere else.
    auto st = w.outcome({{4, 0}, 2, 3}, taxi::Pickup);
    REQUIRE(st.reward == -1);
    REQUIRE(st.next.passenger == in_taxi);
    REQUIRE(w.outcome({{4, 1}, 2, 3}, taxi::Pickup).reward == -10);
    REQUIRE(w.outcome({{0, 0}, 2, 3}, taxi::Pickup).reward == -10);        // another rank
    REQUIRE(w.outcome({{4, 0}, in_taxi, 3}, taxi::Pickup).reward == -10);  // already riding
    // Dropoff at the destination (B = (4, 3)) ends the episode with +20.
    st = w.outcome({{4, 3}, in_taxi, 3}, taxi::Dropoff);
    REQUIRE(st.reward == 20);
    REQUIRE(st.done);
    REQUIRE(st.success);
    REQUIRE(st.next.passenger == 3);
    // At another rank the passenger gets out there (-1); off the ranks, or alone, -10.
    st = w.outcome({{0, 4}, in_taxi, 3}, taxi::Dropoff);
    REQUIRE(st.reward == -1);
    REQUIRE_FALSE(st.done);
    REQUIRE(st.next.passenger == 1);
    REQUIRE(w.outcome({{2, 2}, in_taxi, 3}, taxi::Dropoff).reward == -10);
    REQUIRE(w.outcome({{4, 3}, 0, 3}, taxi::Dropoff).reward == -10);
}

TEST_CASE("taxi: the start distribution is Taxi-v3's 300 states", "[taxi]") {
    const taxi::TaxiWorld w(taxi::classic());
    const auto starts = w.starts();
    REQUIRE(starts.size() == 300);
    const std::set<int> allowed(starts.begin(), starts.end());
    learn::Rng rng(7);
    std::set<int> drawn;
    for (int i = 0; i < 20'000; ++i) {
        const int id = w.index_of(w.start(rng));
        REQUIRE(allowed.count(id) == 1);
        drawn.insert(id);
    }
    REQUIRE(drawn.size() == 300);
}

TEST_CASE("taxi: value iteration gives the optimum 13.07 steps, return 7.93", "[taxi]") {
    const taxi::TaxiWorld w(taxi::classic());
    const auto steps = learn::shortest_steps(w, taxi::PrimitiveCount);
    double sum = 0;
    int longest = 0;
    for (int s : w.starts()) {
        sum += steps[std::size_t(s)];
        longest = std::max(longest, steps[std::size_t(s)]);
    }
    REQUIRE(sum / 300 == Approx(13.07));
    REQUIRE(longest == 18);
    // Every step costs 1 and the delivery pays 20: the return is 21 - steps.
    REQUIRE(21 - sum / 300 == Approx(7.93));
}

// ---------------------------------------------------------------------------------------------
// Taxi: the relational view

namespace {

// Independent references for the relations: walk the taxi's row cell by cell toward the
// target's column; the first wall crossed is the blocking wall; its extent is found by
// scanning its column up and down.
struct ReferenceTaxi {
    const taxi::TaxiWorld& w;
    const taxi::Layout& l = w.layout();

    taxi::Cell target(const taxi::State& s) const {
        return l.ranks[std::size_t(s.passenger == w.in_taxi() ? s.destination : s.passenger)];
    }
    // The column boundary b (a wall between b and b + 1) first crossed, or -1.
    int first_wall(const taxi::State& s) const {
        const taxi::Cell t = target(s);
        for (int c = s.taxi.col; c != t.col; c += t.col > c ? 1 : -1) {
            const int b = t.col > c ? c : c - 1;
            if (l.wall_east(s.taxi.row, b)) return b;
        }
        return -1;
    }
    std::pair<int, int> extent(int b, int row) const {
        int top = row, bottom = row;
        while (top > 0 && l.wall_east(top - 1, b)) --top;
        while (bottom < l.rows - 1 && l.wall_east(bottom + 1, b)) ++bottom;
        return {top, bottom};
    }
    bool holds(taxi::Relation r, const taxi::State& s) const {
        const taxi::Cell t = target(s);
        const bool riding = s.passenger == w.in_taxi();
        const int b = first_wall(s);
        switch (r) {
            case taxi::InPickupPosition:
                return !riding && s.taxi == t;
            case taxi::InDeliveryPosition:
                return riding && s.taxi == t;
            case taxi::WithPassenger:
                return riding;
            case taxi::NextToBorder:
                return b >= 0 && (b == s.taxi.col || b == s.taxi.col - 1);
            case taxi::InCorner:
                return (s.taxi.row == 0 || s.taxi.row == l.rows - 1) &&
                       (s.taxi.col == 0 || s.taxi.col == l.cols - 1);
            case taxi::InFrontOfGoal:
                return s.taxi.col == t.col && s.taxi.row != t.row;
            case taxi::InBlockedArea:
                return b >= 0;
            case taxi::OnBorderOfBlockedArea: {
                if (b < 0) return false;
                const auto [top, bottom] = extent(b, s.taxi.row);
                return top == 0 ? s.taxi.row == bottom : s.taxi.row == top;
            }
        }
        return false;
    }
};

}  // namespace

TEST_CASE("taxi: each relation agrees with an independent reference on every state", "[taxi]") {
    for (const auto& name : taxi::variant_names()) {
        const taxi::TaxiWorld w(*taxi::layout_named(name));
        const ReferenceTaxi ref{w};
        for (int i = 0; i < w.state_count(); ++i) {
            const taxi::State s = w.state_at(i);
            for (int r = 0; r < taxi::RelationCount; ++r) {
                CAPTURE(name, s.taxi.row, s.taxi.col, s.passenger, s.destination,
                        taxi::relation_table()[std::size_t(r)].name);
                REQUIRE(w.holds(taxi::Relation(r), s) == ref.holds(taxi::Relation(r), s));
            }
        }
    }
}

TEST_CASE("taxi: every r-action's moves do what its definition says", "[taxi]") {
    for (const auto& name : taxi::variant_names()) {
        const taxi::TaxiWorld w(*taxi::layout_named(name));
        for (int i = 0; i < w.state_count(); ++i) {
            const taxi::State s = w.state_at(i);
            if (s.passenger == s.destination) continue;  // delivered: never played from
            const taxi::Cell t = w.target(s);
            const int d = std::abs(s.taxi.row - t.row) + std::abs(s.taxi.col - t.col);
            const bool blocked = w.holds(taxi::InBlockedArea, s);
            REQUIRE(w.applicable(s) != 0);  // a policy is never stuck
            for (int a = 0; a < taxi::RActionCount; ++a)
                for (int m : w.instantiations(s, a)) {
                    const auto st = w.outcome(s, m);
                    const taxi::Cell to = st.next.taxi;
                    const int d2 = std::abs(to.row - t.row) + std::abs(to.col - t.col);
                    CAPTURE(name, s.taxi.row, s.taxi.col, s.passenger, s.destination,
                            taxi::raction_table()[std::size_t(a)].name, m);
                    switch (a) {
                        case taxi::PickUp:
                            REQUIRE(st.next.passenger == w.in_taxi());
                            break;
                        case taxi::DropOff:
                            REQUIRE(st.success);
                            break;
                        case taxi::DropOffAtOtherRank:
                        case taxi::PickUpAtEmptyRank:
                            REQUIRE(st.next.taxi == s.taxi);
                            break;
                        case taxi::ApproachTarget:
                        case taxi::ApproachHorizontally:
                        case taxi::ApproachVertically:
                        case taxi::ApproachInBlockedArea:
                            REQUIRE(d2 == d - 1);
                            break;
                        case taxi::RetreatFromTarget:
                        case taxi::RetreatHorizontally:
                        case taxi::RetreatVertically:
                            REQUIRE(d2 == d + 1);
                            break;
                        default:
                            REQUIRE(to != s.taxi);
                            break;
                    }
                    if (a >= taxi::ApproachTarget && a <= taxi::ApproachVertically)
                        REQUIRE_FALSE(blocked);
                    if (a == taxi::LeaveBlockedArea || a == taxi::MoveTowardOpening ||
                        a == taxi::ApproachInBlockedArea)
                        REQUIRE(blocked);
                    if (a == taxi::LeaveBlockedArea)
                        REQUIRE_FALSE(w.holds(taxi::InBlockedArea, st.next));
                    if (a == taxi::EnterBlockedArea) {
                        REQUIRE_FALSE(blocked);
                        REQUIRE(w.holds(taxi::InBlockedArea, st.next));
                    }
                }
        }
    }
}

TEST_CASE("taxi: the r-space admits an optimal policy on every variant", "[taxi]") {
    // Approach while not blocked, else head for the opening: optimal on all three maps.
    const std::vector<int> order{taxi::PickUp, taxi::DropOff, taxi::ApproachTarget,
                                 taxi::MoveTowardOpening};
    for (const auto& name : taxi::variant_names()) {
        const taxi::TaxiWorld w(*taxi::layout_named(name));
        const auto moves = [&](const taxi::State& s) {
            for (int a : order)
                if (auto m = w.instantiations(s, a); !m.empty()) return m;
            return std::vector<int>{};
        };
        const auto r = learn::evaluate_chain(w, moves, w.starts(), w.max_steps());
        const auto steps = learn::shortest_steps(w, taxi::PrimitiveCount);
        double optimum = 0;
        for (int s : w.starts()) optimum += steps[std::size_t(s)];
        optimum /= double(w.starts().size());
        CAPTURE(name);
        REQUIRE(r.success_rate == Approx(1.0));
        REQUIRE(r.mean_steps == Approx(optimum));
    }
}

TEST_CASE("taxi: rQ-learning is near-optimal after 500 episodes and transfers", "[taxi]") {
    const taxi::TaxiWorld classic(taxi::classic()), augmented(taxi::augmented()),
        modified(taxi::modified());
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        CAPTURE(seed);
        learn::QTable q;
        learn::Rng rng(seed);
        taxi::TaxiWorld w = classic;
        learn::train(w, q, small_settings(w.max_steps()), rng, 0, 500);
        REQUIRE(q.rstates() <= 40);
        REQUIRE(q.pairs() <= 100);
        const auto r = learn::evaluate_chain(w, greedy_moves(w, q), w.starts(), w.max_steps());
        REQUIRE(r.success_rate == Approx(1.0));
        REQUIRE(r.mean_steps <= 14.0);

        // Learned on `augmented`, played on `modified` with no further learning.
        learn::QTable qa;
        taxi::TaxiWorld a = augmented;
        learn::train(a, qa, small_settings(a.max_steps()), rng, 0, 500);
        const auto t = learn::evaluate_chain(modified, greedy_moves(modified, qa),
                                             modified.starts(), modified.max_steps());
        REQUIRE(t.success_rate == Approx(1.0));
    }
}

TEST_CASE("taxi: flat Q-learning over Taxi-v3's 500 states becomes optimal", "[taxi]") {
    taxi::TaxiWorld w(taxi::classic());
    learn::FlatView<taxi::TaxiWorld> flat(w);
    learn::QTable q;
    learn::Rng rng(1);
    learn::LearnerSettings set = small_settings(w.max_steps());
    set.method = learn::Method::OneStep;  // ordinary one-step Q-learning
    learn::train(flat, q, set, rng, 0, 6000);
    const auto moves = [&](const taxi::State& s) {
        return std::vector<int>{q.greedy_known(w.state_id(s), w.primitive_applicable(s))};
    };
    const auto r = learn::evaluate_chain(w, moves, w.starts(), w.max_steps());
    REQUIRE(r.success_rate == Approx(1.0));
    REQUIRE(r.mean_steps == Approx(13.07));
}

// ---------------------------------------------------------------------------------------------
// Policy iteration over an r-space (issue 10's tiny-domain check)

TEST_CASE("policy iteration finds the best r-space policy of the grid and the taxi", "[pi]") {
    {
        // Start from the worst choice: increase the distance wherever that is possible.
        const grid::GridWorld g(5, 5);
        learn::RSpaceChoice worst;
        const grid::State middle{{2, 2}, {0, 4}}, corner{{0, 0}, {3, 3}};
        worst[g.rstate(middle)] = grid::IncreaseDistance;
        const auto start = learn::evaluate_rspace(g, worst, g.starts(), g.max_steps());
        REQUIRE(start.success_rate < 1.0);
        const auto pi = learn::optimize_rspace(g, g.starts(), g.max_steps(), worst);
        REQUIRE(pi.converged);
        REQUIRE(pi.best.at(g.rstate(middle)) == grid::ReduceDistance);
        REQUIRE(learn::rspace_action(g, pi.best, corner) == grid::ReduceDistance);
        REQUIRE(pi.best_mean == Approx(g.optimal_mean_steps()));
    }
    {
        // From "retreat wherever possible" to the optimum, which this r-space allows.
        const taxi::TaxiWorld w(taxi::classic());
        learn::RSpaceChoice retreat;
        for (int i = 0; i < w.state_count(); ++i) {
            const taxi::State s = w.state_at(i);
            if (w.applicable(s) >> taxi::RetreatFromTarget & 1)
                retreat[w.rstate(s)] = taxi::RetreatFromTarget;
        }
        const auto pi = learn::optimize_rspace(w, w.starts(), w.max_steps(), retreat);
        REQUIRE(pi.means.front() > 100);
        REQUIRE(pi.best_mean == Approx(13.07));
        const auto again = learn::evaluate_rspace(w, pi.best, w.starts(), w.max_steps());
        REQUIRE(again.mean_steps == Approx(pi.best_mean));
    }
}

// ---------------------------------------------------------------------------------------------
// The command line

TEST_CASE("train and eval --domain grid: learned on 5x5, optimal on 25x20", "[cli-domains]") {
    const rookie::testing::TempDir dir;
    const std::string db = (dir / "r.db").string();
    auto r = run_command(rookie_binary() + " train --domain grid --episodes 20 --json --db " + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"name\":\"grid-5x5-s1\""));
    REQUIRE_THAT(r.out, Catch::Contains("\"r_states\":2,\"pairs\":3"));
    r = run_command(rookie_binary() + " eval --domain grid --size 25x20 --paths 6 --json --db " +
                    db);
    REQUIRE(r.exit_code == 0);
    auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("method") == "exact");
    REQUIRE(j.at("starts") == 249500);
    REQUIRE(j.at("mean_steps").get<double>() == Approx(15.0).margin(1e-9));
    REQUIRE(j.at("optimal_steps").get<double>() == Approx(15.0).margin(1e-9));
    REQUIRE(j.at("success_rate").get<double>() == Approx(1.0).margin(1e-12));
    REQUIRE(j.at("paths").size() == 6);
    // A grid too large for the exact chain is evaluated from 10,000 episodes, and says so
    // (300 x 300: 8.1e9 states, more than an int holds).
    r = run_command(rookie_binary() + " eval --domain grid --size 300x300 --json --db " + db);
    REQUIRE(r.exit_code == 0);
    j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("method") == "sampled");
    REQUIRE(j.at("starts") == 10000);
    REQUIRE(j.at("success_rate").get<double>() == Approx(1.0).margin(1e-12));
}

TEST_CASE("train and eval --domain taxi: relational, flat, transfer", "[cli-domains]") {
    const rookie::testing::TempDir dir;
    const std::string db = (dir / "r.db").string();
    const auto rookie = [&](const std::string& args) {
        return run_command(rookie_binary() + " " + args + " --db " + db);
    };
    auto r = rookie("train --domain taxi --variant augmented --json");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"name\":\"taxi-augmented-s1\""));
    r = rookie("eval --domain taxi --variant modified --policy taxi-augmented-s1 --json");
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("learned_on") == "augmented");
    REQUIRE(j.at("environment") == "modified");
    REQUIRE(j.at("success_rate").get<double>() == Approx(1.0).margin(1e-12));

    r = rookie("train --domain taxi --baseline flat --episodes 200 --quiet");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("taxi-classic-flat-s1: 200 episodes"));
    // A flat policy's states exist only where it learned.
    r = rookie("eval --domain taxi --policy taxi-classic-flat-s1 --variant augmented");
    REQUIRE(r.exit_code == 2);
    REQUIRE_THAT(r.err, Catch::Contains("is flat"));
    // Resuming keeps the environment and the flat view.
    r = rookie("train --domain taxi --name taxi-classic-flat-s1 --resume --episodes 300 --json");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"environment\":\"classic\",\"flat\":true"));
    REQUIRE_THAT(r.out, Catch::Contains("\"episodes\":300"));
    // ... and asking for another place on resume is refused.
    r = rookie(
        "train --domain taxi --name taxi-classic-flat-s1 --resume --episodes 400 "
        "--variant augmented");
    REQUIRE(r.exit_code == 2);
    REQUIRE_THAT(r.err, Catch::Contains("--resume keeps that"));
}

TEST_CASE("grid and taxi commands refuse bad input with one line", "[cli-domains]") {
    const rookie::testing::TempDir dir;
    const std::string db = (dir / "r.db").string();
    struct Case {
        std::string args;
        int exit_code;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"train --domain grid --size 0x5", 2, "grid size '0x5'"},
        {"train --domain grid --size big", 2, "is not WxH"},
        {"train --domain grid --size 1000x1000 --baseline flat", 2, "keeps a table over every"},
        {"train --domain taxi --variant huge", 2, "huge"},
        {"train --domain krk --baseline flat", 2, "--baseline flat is for"},
        {"train --domain grid --defender optimal", 2, "--defender applies to --domain krk"},
        {"train --size 5x6", 2, "KRK board size '5x6' is not N or NxN"},
        {"train --domain taxi --size 5x5", 2, "--size applies to --domain krk or grid"},
        {"train --domain grid --variant modified", 2, "--variant applies to --domain taxi"},
        {"eval --domain grid --variant classic", 2, "--variant applies to --domain taxi"},
        {"eval --domain taxi --positions 5", 2, "--positions is the KRK protocol"},
        {"eval --domain taxi --policy nothing", 3, "no database"},
        {"train --domain grid --episodes 5 --quiet", 0, ""},  // now there is a database
        {"eval --domain taxi --policy nothing", 3, "no policy 'nothing'"},
        {"eval --domain taxi", 3, "no taxi policy"},
        {"eval --domain taxi --policy grid-5x5-s1", 3, "is a grid policy, not taxi"},
        {"explain --domain taxi 8/8/8/8/8/8/8/8", 2, "add --list"},
    };
    for (const auto& c : cases) {
        const auto r = run_command(rookie_binary() + " " + c.args + " --db " + db);
        CAPTURE(c.args, r.err);
        REQUIRE(r.exit_code == c.exit_code);
        if (c.exit_code == 0) continue;
        REQUIRE_THAT(r.err, Catch::Contains(c.message));
        REQUIRE(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("docs/grid.md and docs/taxi.md are what explain --list --markdown prints",
          "[cli-domains]") {
    for (const char* domain : {"grid", "taxi"}) {
        const auto r =
            run_command(rookie_binary() + " explain --domain " + domain + " --list --markdown");
        REQUIRE(r.exit_code == 0);
        // Regenerate with: build/rookie explain --domain D --list --markdown > docs/D.md
        const auto doc = rookie::testing::read_file(std::filesystem::path(ROOKIE_SOURCE_DIR) /
                                                    "docs" / (std::string(domain) + ".md"));
        CAPTURE(domain);
        REQUIRE(doc == r.out);
    }
}
