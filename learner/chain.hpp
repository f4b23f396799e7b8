#pragma once
// Exact evaluation of a fixed policy on a small domain whose states can be enumerated: the
// Markov chain the policy induces, followed for at most `horizon` steps (the episode limit).
//
// A domain that models EnumerableDomain numbers its states 0..state_count()-1 and gives the
// deterministic outcome of each primitive action. A policy is a function from a state to the
// primitive actions it may take there, one chosen uniformly at random (an r-action's
// instantiations; one action for a flat greedy policy). Then, for every state s and t steps to
// go,
//     E_t(s) = 1 + sum over the policy's actions a of E_{t-1}(next(s, a)) / n(s)
//     P_t(s) = the same average of P_{t-1}(next), with 1 for a successful end, 0 for a failure
// where a finished episode contributes E = 0 from then on; E_H and P_H are the expected steps
// (a stopped episode counts its H steps) and the success probability. The sweeps stop early
// once nothing changes, so a policy that always finishes costs as many sweeps as its longest
// episode.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rl/domain.hpp"

namespace rookie::learn {

template <class D>
concept EnumerableDomain = requires(const D& d, const typename D::State& s, int state, int a) {
    { d.state_count() } -> std::convertible_to<std::int64_t>;  // must fit an int to enumerate
    { d.state_at(state) } -> std::same_as<typename D::State>;
    { d.index_of(s) } -> std::convertible_to<int>;
    { d.outcome(s, a) } -> std::same_as<Step<typename D::State>>;
};

struct ChainResult {
    double mean_steps = 0;        // over the starts, stopped episodes counted at the horizon
    double success_rate = 0;      // mean probability of success within the horizon
    double worst_steps = 0;       // the largest expected steps of a start
    int sweeps = 0;               // how many steps of look-ahead it took to settle
    std::vector<double> steps;    // per start, in the order given
    std::vector<double> success;  // per start
};

/// `moves(state)` lists the primitive actions the policy chooses among in that state (an empty
/// list means the policy is stuck: the episode fails there).
template <EnumerableDomain D, class Moves>
ChainResult evaluate_chain(const D& d, Moves moves, const std::vector<int>& starts, int horizon) {
    constexpr int Success = -1, Failure = -2;
    struct Edge {
        int next;
        double p;
    };
    if (d.state_count() > std::numeric_limits<int>::max())
        throw std::length_error("evaluate_chain: too many states to enumerate");
    const int n = static_cast<int>(d.state_count());
    std::vector<std::uint32_t> begin(std::size_t(n) + 1, 0);
    std::vector<Edge> edges;
    for (int i = 0; i < n; ++i) {
        begin[std::size_t(i)] = static_cast<std::uint32_t>(edges.size());
        const auto s = d.state_at(i);
        const std::vector<int> acts = moves(s);
        for (int a : acts) {
            const auto st = d.outcome(s, a);
            const int next = st.done ? (st.success ? Success : Failure) : d.index_of(st.next);
            edges.push_back({next, 1.0 / double(acts.size())});
        }
    }
    begin[std::size_t(n)] = static_cast<std::uint32_t>(edges.size());

    std::vector<double> e(std::size_t(n), 0), p(std::size_t(n), 0), e2(e), p2(p);
    ChainResult out;
    for (int t = 1; t <= horizon; ++t) {
        double change = 0;
        for (int i = 0; i < n; ++i) {
            const auto lo = begin[std::size_t(i)], hi = begin[std::size_t(i) + 1];
            if (lo == hi) {  // stuck: the episode ends here, a failure
                e2[std::size_t(i)] = 0;
                p2[std::size_t(i)] = 0;
                continue;
            }
            double ei = 1, pi = 0;
            for (auto k = lo; k < hi; ++k) {
                const Edge& x = edges[k];
                if (x.next >= 0) {
                    ei += x.p * e[std::size_t(x.next)];
                    pi += x.p * p[std::size_t(x.next)];
                } else if (x.next == Success) {
                    pi += x.p;
                }
            }
            change = std::max(
                {change, std::abs(ei - e[std::size_t(i)]), std::abs(pi - p[std::size_t(i)])});
            e2[std::size_t(i)] = ei;
            p2[std::size_t(i)] = pi;
        }
        e.swap(e2);
        p.swap(p2);
        out.sweeps = t;
        if (change < 1e-12) break;
    }
    double sum_e = 0, sum_p = 0;
    for (int s : starts) {
        out.steps.push_back(e[std::size_t(s)]);
        out.success.push_back(p[std::size_t(s)]);
        sum_e += e[std::size_t(s)];
        sum_p += p[std::size_t(s)];
        out.worst_steps = std::max(out.worst_steps, e[std::size_t(s)]);
    }
    if (!starts.empty()) {
        out.mean_steps = sum_e / double(starts.size());
        out.success_rate = sum_p / double(starts.size());
    }
    return out;
}

/// The fewest steps from each start to a successful end (breadth-first over the primitive
/// actions, 0..actions-1); -1 where success cannot be reached.
template <EnumerableDomain D>
std::vector<int> shortest_steps(const D& d, int actions) {
    if (d.state_count() > std::numeric_limits<int>::max())
        throw std::length_error("shortest_steps: too many states to enumerate");
    const int n = static_cast<int>(d.state_count());
    // Bellman-Ford on unit costs: steps(s) = 1 + min over a of steps(next), 0 past the end.
    std::vector<int> steps(std::size_t(n), -1);
    for (bool changed = true; changed;) {
        changed = false;
        for (int i = 0; i < n; ++i) {
            const auto s = d.state_at(i);
            int best = steps[std::size_t(i)];
            for (int a = 0; a < actions; ++a) {
                const auto st = d.outcome(s, a);
                int via = -1;
                if (st.done) {
                    if (st.success) via = 1;
                } else if (const int k = steps[std::size_t(d.index_of(st.next))]; k >= 0) {
                    via = k + 1;
                }
                if (via > 0 && (best < 0 || via < best)) best = via;
            }
            if (best != steps[std::size_t(i)]) {
                steps[std::size_t(i)] = best;
                changed = true;
            }
        }
    }
    return steps;
}

}  // namespace rookie::learn
