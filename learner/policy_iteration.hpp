#pragma once
// The best policy an r-space allows on a small enumerable domain, by policy iteration over the
// exact model (the generic counterpart of domains/krk/optimize.hpp).
//
// An r-space policy names one r-action per r-state; in a state where that r-action has no
// instantiation it takes the first applicable one (as a learned policy does where it has no
// experience). One iteration:
//   1. evaluate the policy exactly: V(s), the expected steps to the end from every state
//      (evaluate_chain), and the expected visits of every state from the start distribution;
//   2. in each r-state choose the r-action a that minimises the visit-weighted
//      sum over its states s of Q(s, a) = 1 + mean over a's instantiations of V(next);
//   3. stop when no r-state changes, or when a policy repeats (aggregating states into
//      r-states makes the problem non-Markovian, so the iteration may cycle); the best policy
//      seen is kept.

#include <map>
#include <set>
#include <vector>

#include "learner/chain.hpp"

namespace rookie::learn {

template <class D>
concept RelationalDomain = EnumerableDomain<D> &&
    requires(const D& d, const typename D::State& s, int a) {
    { d.rstate(s) } -> std::convertible_to<RStateKey>;
    { d.applicable(s) } -> std::convertible_to<ActionMask>;
    { d.instantiations(s, a) } -> std::same_as<std::vector<int>>;
};

using RSpaceChoice = std::map<RStateKey, int>;

struct RSpaceIteration {
    RSpaceChoice best;
    double best_mean = 0;
    std::vector<double> means;  // the policy's mean steps before each iteration's improvement
    bool converged = false;     // false: a cycle or the iteration limit ended it
};

/// The r-action `choice` plays in s.
template <RelationalDomain D>
int rspace_action(const D& d, const RSpaceChoice& choice, const typename D::State& s) {
    const ActionMask mask = d.applicable(s);
    if (!mask) return -1;
    const auto it = choice.find(d.rstate(s));
    if (it != choice.end() && (mask >> it->second & 1)) return it->second;
    return std::countr_zero(mask);
}

template <RelationalDomain D>
ChainResult evaluate_rspace(const D& d, const RSpaceChoice& choice, const std::vector<int>& starts,
                            int horizon) {
    return evaluate_chain(
        d,
        [&](const typename D::State& s) {
            const int a = rspace_action(d, choice, s);
            return a < 0 ? std::vector<int>{} : d.instantiations(s, a);
        },
        starts, horizon);
}

template <RelationalDomain D>
RSpaceIteration optimize_rspace(const D& d, const std::vector<int>& starts, int horizon,
                                RSpaceChoice choice = {}, int max_iterations = 50) {
    if (d.state_count() > std::numeric_limits<int>::max())
        throw std::length_error("optimize_rspace: too many states to enumerate");
    const int n = static_cast<int>(d.state_count());
    std::vector<int> all(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) all[std::size_t(i)] = i;
    RSpaceIteration out;
    std::set<RSpaceChoice> seen;
    for (int it = 0; it < max_iterations; ++it) {
        const ChainResult values = evaluate_rspace(d, choice, all, horizon);
        double mean = 0;
        for (int s : starts) mean += values.steps[std::size_t(s)];
        mean /= double(starts.size());
        out.means.push_back(mean);
        if (it == 0 || mean < out.best_mean) {
            out.best = choice;
            out.best_mean = mean;
        }
        if (!seen.insert(choice).second) return out;  // a cycle

        // Expected visits from the start distribution, step by step up to the horizon.
        std::vector<double> visits(std::size_t(n), 0), now(std::size_t(n), 0), next(now);
        for (int s : starts) now[std::size_t(s)] += 1.0 / double(starts.size());
        for (int t = 0; t < horizon; ++t) {
            std::fill(next.begin(), next.end(), 0.0);
            double mass = 0;
            for (int i = 0; i < n; ++i) {
                if (now[std::size_t(i)] == 0) continue;
                visits[std::size_t(i)] += now[std::size_t(i)];
                const auto s = d.state_at(i);
                const int a = rspace_action(d, choice, s);
                if (a < 0) continue;
                const auto acts = d.instantiations(s, a);
                for (int m : acts) {
                    const auto st = d.outcome(s, m);
                    if (st.done) continue;
                    const double p = now[std::size_t(i)] / double(acts.size());
                    next[std::size_t(d.index_of(st.next))] += p;
                    mass += p;
                }
            }
            now.swap(next);
            if (mass < 1e-12) break;
        }

        // Improvement: per r-state, the r-action of the least visit-weighted cost. States the
        // policy never visits keep a tiny weight, so that every r-state is improved (a policy
        // that never picks the passenger up must still learn to drop them off).
        for (double& v : visits) v += 1e-9;
        std::map<RStateKey, std::map<int, double>> cost;
        std::map<RStateKey, ActionMask> offered;
        for (int i = 0; i < n; ++i) {
            const auto s = d.state_at(i);
            const ActionMask mask = d.applicable(s);
            if (!mask) continue;
            offered[d.rstate(s)] |= mask;
        }
        for (int i = 0; i < n; ++i) {
            const double w = visits[std::size_t(i)];
            const auto s = d.state_at(i);
            const ActionMask mask = d.applicable(s);
            if (!mask) continue;
            const RStateKey r = d.rstate(s);
            for (ActionMask m = offered[r]; m; m &= m - 1) {
                const int a = std::countr_zero(m);
                const int played = (mask >> a & 1) ? a : std::countr_zero(mask);
                const auto acts = d.instantiations(s, played);
                double q = 1;
                for (int x : acts) {
                    const auto st = d.outcome(s, x);
                    if (!st.done)
                        q += values.steps[std::size_t(d.index_of(st.next))] / double(acts.size());
                }
                cost[r][a] += w * q;
            }
        }
        RSpaceChoice improved = choice;
        for (const auto& [r, by_action] : cost) {
            const auto current = choice.find(r);
            int best = current != choice.end() && by_action.count(current->second)
                           ? current->second
                           : by_action.begin()->first;
            for (const auto& [a, c] : by_action)
                if (c < by_action.at(best) - 1e-9) best = a;
            improved[r] = best;
        }
        if (improved == choice) {
            out.converged = true;
            return out;
        }
        choice = improved;
    }
    return out;
}

}  // namespace rookie::learn
