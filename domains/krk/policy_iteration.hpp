#pragma once
// The damped policy iteration over r-space policies that the optimiser (optimize.hpp) and the
// front (front.hpp) share: scoring every offered r-action in every r-state under a base policy,
// the switches that scoring proposes, and the damped loop that applies them. Internal to
// domains/krk: the callers' headers say what the iteration does.

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "domains/krk/optimize.hpp"
#include "domains/krk/rspace_chain.hpp"

namespace rookie::krk::iteration {

/// Each offered r-action's score in each r-state (lower is better) and the r-actions offered.
struct Scores {
    std::unordered_map<RState, std::array<double, RActionCount>> score;
    std::unordered_map<RState, learn::ActionMask> candidates;
};

/// Adds `weight` times each r-action's score under `base` (whose values against `defender`
/// are e): the visit-weighted sum over the r-state's positions of 1 + the expected moves after
/// the r-action's moves, positions where it has no move counting their fallback.
template <class Tables>
void add_scores(const Tables& t, const RSpacePolicy& base, const std::vector<double>& e,
                Defender defender, double weight, Scores& out) {
    const std::uint32_t nw = t.graph().white_count();
    const std::vector<double> eb = chain::black_values(t, e, defender);
    const std::vector<double> d = chain::occupancy(
        t, [&](std::uint32_t w) { return chain::choice(t, base, w); }, defender);
    for (std::uint32_t w = 0; w < nw; ++w) {
        const RState s = t.rstate(w);
        auto [entry, fresh] = out.score.try_emplace(s);
        if (fresh) entry->second.fill(0);
        out.candidates[s] |= t.applicable(w) & ~(learn::ActionMask{1} << chain::AnyMove);
    }
    for (std::uint32_t w = 0; w < nw; ++w) {
        const RState s = t.rstate(w);
        const double fallback_q = chain::q_value(t, eb, w, chain::choice(t, {}, w));
        auto& sc = out.score[s];
        for (learn::ActionMask m = out.candidates[s]; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            const double q = (t.applicable(w) >> a & 1) ? chain::q_value(t, eb, w, a) : fallback_q;
            sc[std::size_t(a)] += weight * d[w] * q;
        }
    }
}

/// Switching r-state s to r-action `to` gains `gain` in score.
struct Switch {
    double gain;
    RState s;
    int to;
};

/// Each r-state's best-scoring r-action where it differs from base's, largest gain first.
[[nodiscard]] inline std::vector<Switch> switches_from(const Scores& scores,
                                                       const RSpacePolicy& base) {
    std::vector<Switch> out;
    for (const auto& [s, sc] : scores.score) {
        const learn::ActionMask cands = scores.candidates.at(s);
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

/// How a judge rates a policy: fewer held starts first, then the lower objective. The step's
/// figures are the ones progress reports.
struct Judgement {
    std::size_t held = 0;
    double objective = 0;
    OptimizeStep step;

    [[nodiscard]] bool better_than(const Judgement& o) const {
        return held != o.held ? held < o.held : objective < o.objective - 1e-12;
    }
};

/// The damped policy iteration from `start`: judge(policy) gives {Judgement, State} for each
/// policy evaluated, propose(best, its State) the switches to try next. The budget of switches
/// a step may make is every r-state at first, halved whenever a step fails to improve on the
/// best policy found or would return to a policy seen before. It stops when no r-state would
/// change, when a single switch fails (and `patience` more single switches, the next ones in
/// the proposal's order, fail after it), or after max_iterations.
template <class Judge, class Propose>
OptimizeResult damped_iteration(const RSpacePolicy& start, int max_iterations, Judge&& judge,
                                Propose&& propose,
                                const std::function<void(const OptimizeStep&)>& progress,
                                int patience = 0) {
    OptimizeResult out;
    RSpacePolicy policy = start;
    Judgement best_judgement;
    decltype(judge(policy).second) best_state{};
    std::set<std::map<RState, int>> seen;
    auto key = [](const RSpacePolicy& p) { return std::map<RState, int>(p.begin(), p.end()); };
    std::size_t budget = std::numeric_limits<std::size_t>::max();
    std::vector<Switch> switches;  // the best policy's, proposed once for each best
    bool fresh = false;
    int misses = 0;  // single switches in a row that failed
    for (int it = 1;; ++it) {
        auto [judgement, state] = judge(policy);
        OptimizeStep step = judgement.step;
        step.iteration = it;
        seen.insert(key(policy));
        bool stop = false;
        if (it == 1 || judgement.better_than(best_judgement)) {
            best_judgement = judgement;
            out.best_mean = judgement.objective;
            out.best = policy;
            best_state = std::move(state);
            fresh = true;
            misses = 0;
        } else if (budget == 1) {
            if (misses < patience)
                ++misses;  // try the next single switch
            else
                stop = true;  // not even the single most promising switch improves
        } else {
            budget = std::max<std::size_t>(1, std::min(budget, out.last_switched) / 2);
            ++out.dampings;
        }
        RSpacePolicy next;
        if (!stop) {
            if (fresh) switches = propose(out.best, best_state);
            fresh = false;
            while (true) {
                next = out.best;
                std::size_t n = 0;
                const std::size_t skip = budget == 1 ? std::size_t(misses) : 0;
                for (std::size_t i = skip; i < switches.size() && n < budget; ++i, ++n)
                    next[switches[i].s] = switches[i].to;
                step.changed = int(n);
                if (n == 0 || !seen.count(key(next))) break;
                if (budget == 1 && misses < patience) {
                    ++misses;  // this single switch leads back: try the next one
                    continue;
                }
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

}  // namespace rookie::krk::iteration
