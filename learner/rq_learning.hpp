#pragma once
// rQ-learning (Morales, Table 1) and Watkins's Q(lambda) over r-state/r-action pairs.
//
// One-step rQ-learning, exactly as Table 1:
//     Q(S, A) <- Q(S, A) + alpha (r + gamma max_A' Q(S', A') - Q(S, A))
// with A chosen epsilon-greedily among the r-actions applicable in S, a primitive
// instantiation of A chosen at random by the domain, and max_A' over the r-actions applicable
// in S' (0 when the episode ended).
//
// Watkins's Q(lambda) with replacing traces (the default, lambda = 0.9): after each step the
// TD error delta = r + gamma Q(S', A*) - Q(S, A), A* greedy in S', is applied to every pair in
// proportion to its trace; the trace of (S, A) is set to 1 (replacing), all traces decay by
// gamma lambda, and they are cut to zero after an exploratory (non-greedy) action.
//
// Step sizes: `constant` uses alpha throughout; `visits` uses max(alpha_min, 1 / n(S, A)) where
// n is the pair's visit count (a schedule satisfying the Robbins-Monro conditions once
// alpha_min = 0). Exploration: with probability epsilon a uniformly random applicable r-action,
// otherwise the greedy one (ties to the lowest id). Every random draw comes from the
// generator, so the same seed gives the same Q-table, bit for bit.

#include <algorithm>
#include <bit>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rl/domain.hpp"
#include "rl/qtable.hpp"

namespace rookie::learn {

enum class AlphaSchedule { Constant, Visits };

/// How the learner learns from its games (`train --method`): Watkins's Q(lambda); one-step
/// rQ-learning (the paper's Table 1); or the model-based learner of learner/model_learning.hpp
/// (certainty equivalence over the recorded r-space transitions).
enum class Method { QLambda, OneStep, Model };

struct LearnerSettings {
    double alpha = 0.1;
    double alpha_min = 0.0;  // floor of the `visits` schedule
    AlphaSchedule schedule = AlphaSchedule::Constant;
    double gamma = 0.9;
    double epsilon = 0.1;
    double lambda = 0.9;
    Method method = Method::QLambda;
    double q0 = 0.0;  // initial Q of every pair
    // The prior: the order ties between equal values follow, actions first to last (empty:
    // the ids' order, for KRK the hand-made strategy's). The Q-table carries it.
    std::vector<int> order;
    int max_steps = 10'000;  // a safety cap on an episode's length (domains end theirs)
    // The model-based learner's sweep after each episode: over every r-state of the model (the
    // default), or over those the episode visited only, last first (the ablation ladder's
    // choice on every rung, where the states can be 175,168 positions).
    bool sweep_episode_only = false;
};

struct EpisodeResult {
    int steps = 0;  // primitive steps taken by the learner
    bool success = false;
    double reward = 0;  // undiscounted sum
};

namespace detail {

inline int random_action(ActionMask mask, Rng& rng) {
    const int n = std::popcount(mask);
    int k = std::uniform_int_distribution<int>(0, n - 1)(rng);
    for (ActionMask m = mask;; m &= m - 1)
        if (k-- == 0) return std::countr_zero(m);
}

inline int choose(const QTable& q, RStateKey s, ActionMask mask, double epsilon, Rng& rng) {
    if (std::uniform_real_distribution<double>(0, 1)(rng) < epsilon)
        return random_action(mask, rng);
    return q.greedy(s, mask);
}

inline double step_size(const LearnerSettings& set, const QTable& q, RStateKey s, int a) {
    if (set.schedule == AlphaSchedule::Constant) return set.alpha;
    const auto n = q.entry(s, a).visits;
    return std::max(set.alpha_min, n ? 1.0 / double(n) : 1.0);
}

}  // namespace detail

/// One learning episode from `start`; updates `q` in place.
template <Domain D>
EpisodeResult learn_episode(D& domain, QTable& q, const LearnerSettings& set, Rng& rng) {
    using State = typename D::State;
    EpisodeResult result;
    State s = domain.start(rng);
    RStateKey S = domain.rstate(s);
    ActionMask mask = domain.applicable(s);
    if (!mask) return result;
    int A = detail::choose(q, S, mask, set.epsilon, rng);
    std::vector<std::pair<std::pair<RStateKey, int>, double>> traces;  // small: linear search

    while (result.steps < set.max_steps) {
        const Step<State> st = domain.step(s, A, rng);
        ++result.steps;
        result.reward += st.reward;
        q.visit(S, A);
        const double old = q.value(S, A);
        if (set.method != Method::QLambda) {
            const double target =
                st.done ? st.reward
                        : st.reward + set.gamma * q.best_value(domain.rstate(st.next),
                                                               domain.applicable(st.next));
            q.at(S, A).q = old + detail::step_size(set, q, S, A) * (target - old);
            if (st.done) {
                result.success = st.success;
                break;
            }
            s = st.next;
            S = domain.rstate(s);
            mask = domain.applicable(s);
            if (!mask) break;
            A = detail::choose(q, S, mask, set.epsilon, rng);
            continue;
        }

        // Watkins's Q(lambda), replacing traces.
        RStateKey S2 = 0;
        ActionMask mask2 = 0;
        int A2 = -1, best = -1;
        double delta = st.reward - old;
        if (!st.done) {
            S2 = domain.rstate(st.next);
            mask2 = domain.applicable(st.next);
            if (mask2) {
                A2 = detail::choose(q, S2, mask2, set.epsilon, rng);
                best = q.greedy(S2, mask2);
                if (q.value(S2, A2) == q.value(S2, best)) best = A2;
                delta += set.gamma * q.value(S2, best);
            }
        }
        bool found = false;
        for (auto& [pair, e] : traces)
            if (pair == std::make_pair(S, A)) {
                e = 1.0;
                found = true;
            }
        if (!found) traces.push_back({{S, A}, 1.0});
        const bool greedy_next = A2 >= 0 && A2 == best;
        for (auto& [pair, e] : traces) {
            QEntry& entry = q.at(pair.first, pair.second);
            entry.q += detail::step_size(set, q, pair.first, pair.second) * delta * e;
            e = greedy_next ? e * set.gamma * set.lambda : 0.0;
        }
        if (!greedy_next) traces.clear();
        if (st.done || !mask2) {
            result.success = st.success;
            break;
        }
        s = st.next;
        S = S2;
        A = A2;
    }
    return result;
}

/// Plays one episode greedily (no exploration, no learning), for evaluation.
template <Domain D>
EpisodeResult play_greedy(D& domain, const QTable& q, Rng& rng, int max_steps = 10'000) {
    EpisodeResult result;
    auto s = domain.start(rng);
    while (result.steps < max_steps) {
        const ActionMask mask = domain.applicable(s);
        if (!mask) break;
        const auto st = domain.step(s, q.greedy(domain.rstate(s), mask), rng);
        ++result.steps;
        result.reward += st.reward;
        if (st.done) {
            result.success = st.success;
            break;
        }
        s = st.next;
    }
    return result;
}

/// "constant", "visits": the names `train --alpha-schedule` takes and the database stores.
[[nodiscard]] std::string_view to_string(AlphaSchedule s);
[[nodiscard]] std::optional<AlphaSchedule> parse_schedule(std::string_view name);
/// "qlambda", "q", "model": the names `train --method` takes and the database stores.
[[nodiscard]] std::string_view to_string(Method m);
[[nodiscard]] std::optional<Method> parse_method(std::string_view name);
/// Every method's and every schedule's name, in the enums' order (the command line's choices).
[[nodiscard]] std::vector<std::string> method_names();
[[nodiscard]] std::vector<std::string> schedule_names();

}  // namespace rookie::learn
