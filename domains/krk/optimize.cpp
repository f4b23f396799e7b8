#include "domains/krk/optimize.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace rookie::krk {

namespace {

using chain::AnyMove;
using chain::black_values;
using chain::choice;
using chain::LoopCost;
using chain::occupancy;
using chain::q_value;

// The exact expected moves of a policy, loops capped at LoopCost.
template <class Tables>
std::vector<double> values_of(const Tables& t, const RSpacePolicy& policy, Defender defender,
                              ExactEvaluation* evaluation = nullptr) {
    const auto eval = evaluate_exact(t.graph(), rspace_move_policy(t, policy), defender);
    std::vector<double> e(eval.expected_moves.size());
    for (std::size_t w = 0; w < e.size(); ++w)
        e[w] = std::isfinite(eval.expected_moves[w]) ? eval.expected_moves[w] : LoopCost;
    if (evaluation) *evaluation = eval;
    return e;
}

// The move policy of an r-space policy on either board: the chosen r-action's moves, read from
// the tables, uniformly.
template <class Tables, class P, class Distribution>
void add_rspace_moves(const Tables& t, const RSpacePolicy& policy, const P& p, Distribution& out) {
    const std::uint32_t w = t.graph().id(p);
    const auto moves = t.white_moves(w);
    for (std::uint64_t bits = t.moves(w, choice(t, policy, w)); bits; bits &= bits - 1)
        out.add(moves[std::size_t(std::countr_zero(bits))]);
}

}  // namespace

MovePolicy rspace_move_policy(const KrkTables& tables, const RSpacePolicy& policy) {
    return [&tables, policy](const Position& p, MoveDistribution& out) {
        add_rspace_moves(tables, policy, p, out);
    };
}

SizedMovePolicy rspace_move_policy(const SizedKrkTables& tables, const RSpacePolicy& policy) {
    return [&tables, policy](const sized::Position& p, SizedMoveDistribution& out) {
        add_rspace_moves(tables, policy, p, out);
    };
}

template <class Tables>
RSpacePolicy random_rspace_policy(const Tables& t, std::uint64_t seed) {
    std::map<RState, learn::ActionMask> candidates;  // ordered: the same policy for a seed
    for (std::uint32_t w = 0; w < t.graph().white_count(); ++w)
        candidates[t.rstate(w)] |= t.applicable(w) & ~(learn::ActionMask{1} << AnyMove);
    learn::Rng rng(seed);
    RSpacePolicy out;
    for (const auto& [s, mask] : candidates)
        if (mask) {
            const int k = std::uniform_int_distribution<int>(0, std::popcount(mask) - 1)(rng);
            learn::ActionMask m = mask;
            for (int i = 0; i < k; ++i) m &= m - 1;
            out[s] = std::countr_zero(m);
        }
    return out;
}

namespace {

// Each r-state's best-scoring r-action under `base` (whose values are e) and what switching to
// it gains in visit-weighted white moves, largest gain first.
struct Switch {
    double gain;
    RState s;
    int to;
};

template <class Tables>
std::vector<Switch> switches_of(const Tables& t, const RSpacePolicy& base,
                                const std::vector<double>& e, Defender defender) {
    const std::uint32_t nw = t.graph().white_count();
    const std::vector<double> eb = black_values(t, e, defender);
    const std::vector<double> d = occupancy(
        t, [&](std::uint32_t w) { return choice(t, base, w); }, defender);
    // Score every offered r-action in every r-state; positions where it has no move count
    // their fallback.
    std::unordered_map<RState, std::array<double, RActionCount>> score;
    std::unordered_map<RState, learn::ActionMask> candidates;
    for (std::uint32_t w = 0; w < nw; ++w) {
        const RState s = t.rstate(w);
        auto [entry, fresh] = score.try_emplace(s);
        if (fresh) entry->second.fill(0);
        candidates[s] |= t.applicable(w) & ~(learn::ActionMask{1} << AnyMove);
    }
    for (std::uint32_t w = 0; w < nw; ++w) {
        const RState s = t.rstate(w);
        const int fallback = choice(t, {}, w);
        const double fallback_q = q_value(t, eb, w, fallback);
        auto& sc = score[s];
        for (learn::ActionMask m = candidates[s]; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            sc[std::size_t(a)] +=
                d[w] * ((t.applicable(w) >> a & 1) ? q_value(t, eb, w, a) : fallback_q);
        }
    }
    std::vector<Switch> out;
    for (const auto& [s, sc] : score) {
        const learn::ActionMask cands = candidates[s];
        if (!cands) continue;
        const auto current = base.find(s);
        int now = current != base.end() ? current->second : std::countr_zero(cands);
        if (!(cands >> now & 1)) now = std::countr_zero(cands);
        int best = now;
        for (learn::ActionMask m = cands; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            if (sc[std::size_t(a)] < sc[std::size_t(best)] - 1e-12) best = a;
        }
        if (best != now) out.push_back({sc[std::size_t(now)] - sc[std::size_t(best)], s, best});
    }
    std::sort(out.begin(), out.end(), [](const Switch& a, const Switch& b) {
        return a.gain != b.gain ? a.gain > b.gain : a.s < b.s;
    });
    return out;
}

}  // namespace

template <class Tables>
OptimizeResult optimize_rspace(const Tables& t, Defender defender, const RSpacePolicy& start,
                               int max_iterations,
                               const std::function<void(const OptimizeStep&)>& progress) {
    OptimizeResult out;
    out.best_mean = Infinite;
    RSpacePolicy policy = start;
    std::vector<double> best_values;
    std::set<std::map<RState, int>> seen;
    auto key = [](const RSpacePolicy& p) { return std::map<RState, int>(p.begin(), p.end()); };
    // How many r-states one step may switch: every one at first, halved whenever a step fails
    // to improve on the best policy found or would return to a policy seen before. Every step
    // improves the best policy found.
    std::size_t budget = std::numeric_limits<std::size_t>::max();

    for (int it = 1;; ++it) {
        ExactEvaluation eval;
        std::vector<double> e = values_of(t, policy, defender, &eval);
        OptimizeStep step{it, eval.mean_white_moves, eval.forced_draw_starts, 0};
        seen.insert(key(policy));
        // The mean with loops costing LoopCost each: finite, so that a start that loops (a
        // random policy's) improves measurably; the true mean once nothing loops.
        double objective = 0;
        for (double v : e) objective += v;
        objective /= double(e.size());
        bool stop = false;
        if (it == 1 || objective < out.best_mean - 1e-12) {
            out.best_mean = objective;
            out.best = policy;
            best_values = std::move(e);
        } else if (budget == 1) {
            stop = true;  // not even the single most promising switch improves
        } else {
            budget = std::max<std::size_t>(1, std::min(budget, out.last_switched) / 2);
            ++out.dampings;
        }
        RSpacePolicy next;
        if (!stop) {
            const std::vector<Switch> switches = switches_of(t, out.best, best_values, defender);
            while (true) {
                next = out.best;
                std::size_t n = 0;
                for (const Switch& sw : switches) {
                    if (n == budget) break;
                    next[sw.s] = sw.to;
                    ++n;
                }
                step.changed = int(n);
                if (n == 0 || !seen.count(key(next))) break;
                if (budget == 1) {  // every switch it would make leads back: a cycle
                    out.ending = OptimizeResult::Ending::Cycle;
                    stop = true;
                    break;
                }
                budget = std::max<std::size_t>(1, std::min(budget, n) / 2);
                ++out.dampings;
            }
            if (!stop && step.changed == 0) {
                out.ending = OptimizeResult::Ending::Converged;
                stop = true;
            }
        } else {
            out.ending = OptimizeResult::Ending::Converged;
        }
        out.last_switched = std::size_t(step.changed);
        out.steps.push_back(step);
        if (progress) progress(step);
        if (stop) break;
        if (it >= max_iterations) {
            out.ending = OptimizeResult::Ending::IterationLimit;
            break;
        }
        policy = std::move(next);
    }
    return out;
}

template <class Tables>
std::vector<RStateDifference> compare_to_reference(const Tables& t,
                                                   const std::function<int(std::uint32_t)>& choose,
                                                   const RSpacePolicy& reference,
                                                   Defender defender) {
    const std::uint32_t nw = t.graph().white_count();
    const std::vector<double> eb = black_values(t, values_of(t, reference, defender), defender);
    const std::vector<double> d = occupancy(t, choose, defender);
    double total = 0;
    for (double x : d) total += x;
    std::unordered_map<RState, RStateDifference> by_state;
    std::unordered_map<RState, double> best_visits;
    for (std::uint32_t w = 0; w < nw; ++w) {
        const int mine = choose(w), theirs = choice(t, reference, w);
        if (mine == theirs) continue;
        RStateDifference& diff = by_state[t.rstate(w)];
        diff.rstate = t.rstate(w);
        diff.visit_share += d[w] / total;
        diff.cost += d[w] * (q_value(t, eb, w, mine) - q_value(t, eb, w, theirs));
        if (d[w] > best_visits[diff.rstate]) {
            best_visits[diff.rstate] = d[w];
            diff.chosen = mine;
            diff.reference = theirs;
            diff.example = w;
        }
    }
    std::vector<RStateDifference> out;
    for (const auto& [s, diff] : by_state) out.push_back(diff);
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.cost > b.cost; });
    return out;
}

template <class Tables>
int rspace_choice(const Tables& tables, const RSpacePolicy& policy, std::uint32_t w) {
    return choice(tables, policy, w);
}

// The explicit instantiations: both boards' tables.
template RSpacePolicy random_rspace_policy(const KrkTables&, std::uint64_t);
template OptimizeResult optimize_rspace(const KrkTables&, Defender, const RSpacePolicy&, int,
                                        const std::function<void(const OptimizeStep&)>&);
template std::vector<RStateDifference> compare_to_reference(
    const KrkTables&, const std::function<int(std::uint32_t)>&, const RSpacePolicy&, Defender);
template int rspace_choice(const KrkTables&, const RSpacePolicy&, std::uint32_t);
template RSpacePolicy random_rspace_policy(const SizedKrkTables&, std::uint64_t);
template OptimizeResult optimize_rspace(const SizedKrkTables&, Defender, const RSpacePolicy&, int,
                                        const std::function<void(const OptimizeStep&)>&);
template std::vector<RStateDifference> compare_to_reference(
    const SizedKrkTables&, const std::function<int(std::uint32_t)>&, const RSpacePolicy&, Defender);
template int rspace_choice(const SizedKrkTables&, const RSpacePolicy&, std::uint32_t);

}  // namespace rookie::krk
