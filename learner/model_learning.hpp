#pragma once
// Model-based r-space learning from the games played (`train --method model`): certainty
// equivalence, the limit of Dyna-Q and prioritized sweeping.
//
// Every step the learner plays is recorded as a transition of the r-space: the r-state and
// r-action, the reward, and the next r-state or the end of the episode. The counts are the
// model: P(S' | S, A) and R(S, A) are their frequencies, and the learner's Q-values are the
// model's, Q(S, A) = R(S, A) + gamma sum_S' P(S' | S, A) max_A' Q(S', A') over the pairs tried.
// It acts epsilon-greedily on them (ties to the first in the Q-table's action order). After
// each episode one Gauss-Seidel sweep of value iteration brings them up to date; `publish`
// iterates to convergence and writes them, with each pair's visit count, into a Q-table,
// whose greedy policy is then played and judged like any other.
//
// Nothing but the played transitions enters: no true model, no simulated games. The r-space
// is not Markov (an r-state lumps positions together), so the model is that of the positions
// the learner happened to visit, an estimate; exact evaluation judges its greedy policy.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "learner/rq_learning.hpp"
#include "rl/domain.hpp"
#include "rl/qtable.hpp"

namespace rookie::learn {

/// The model-based learner's default exploration rate (chosen on development seeds; see
/// docs/learner.md).
inline constexpr double ModelEpsilon = 0.5;

/// The default learner's settings, as `rookie train`, the demo and the r-space experiments use
/// them: model-based, ModelEpsilon, the 1/n step-size schedule, the hand-made order.
[[nodiscard]] inline LearnerSettings model_settings() {
    return {.schedule = AlphaSchedule::Visits, .epsilon = ModelEpsilon, .method = Method::Model};
}

class RModel {
  public:
    RModel(int actions, ActionOrder order) : actions_(actions), order_(order) {}

    /// One step: in r-state s action a gave `reward` and either ended the episode or reached
    /// r-state `next` offering `next_mask` (an empty one ends it). Returns s's index.
    std::uint32_t record(RStateKey s, int a, double reward, bool ended, RStateKey next,
                         ActionMask next_mask);
    /// One Gauss-Seidel sweep of value iteration over the values the learner acts on.
    void sweep(double gamma) { sweep(q_, v_, gamma, 1, 0); }
    /// The same over the r-states of these indices only, in this order.
    void sweep(const std::vector<std::uint32_t>& states, double gamma);
    /// The greedy action among `mask` in r-state s (ties and untried pairs by the order).
    [[nodiscard]] int greedy(RStateKey s, ActionMask mask) const;
    /// The model's Q-values iterated to convergence (1e-9, at most 10,000 sweeps), written
    /// into q with each pair's visit count. The values the learner acts on are left as they
    /// are, so a run does not depend on how often it is published.
    void publish(QTable& q, double gamma) const;

    [[nodiscard]] std::size_t rstates() const { return keys_.size(); }
    [[nodiscard]] std::size_t transitions() const { return transitions_; }

    /// The whole model (its counts and the values the learner acts on) as bytes, so that a
    /// run resumed from them goes on exactly as if it had never stopped. The layout is
    /// docs/schema.md's `policy_model`.
    [[nodiscard]] std::string to_bytes() const;
    /// The model that to_bytes() wrote; nullopt when the bytes are not one (truncated, an
    /// index out of range, trailing bytes).
    [[nodiscard]] static std::optional<RModel> from_bytes(std::string_view bytes,
                                                          ActionOrder order);
    [[nodiscard]] int actions() const { return actions_; }
    bool operator==(const RModel& o) const {
        return actions_ == o.actions_ && keys_ == o.keys_ && tried_ == o.tried_ &&
               pairs_ == o.pairs_ && q_ == o.q_ && v_ == o.v_ && transitions_ == o.transitions_;
    }

  private:
    struct Pair {
        std::uint32_t n = 0;
        double reward = 0;                                          // the sum over the tries
        std::vector<std::pair<std::uint32_t, std::uint32_t>> next;  // (r-state index, count)
        bool operator==(const Pair&) const = default;
    };
    std::uint32_t index(RStateKey s);
    std::size_t at(std::uint32_t s, int a) const {
        return std::size_t(s) * std::size_t(actions_) + std::size_t(a);
    }
    double state_value(const std::vector<double>& q, std::uint32_t s) const;
    // Brings the Q-values of r-state s up to date from v; returns the largest change.
    double update(std::vector<double>& q, std::vector<double>& v, std::uint32_t s,
                  double gamma) const;
    // Sweeps over values q, with v the r-states' values (max over the tried pairs) kept in step.
    void sweep(std::vector<double>& q, std::vector<double>& v, double gamma, int sweeps,
               double tolerance) const;

    int actions_;
    ActionOrder order_;
    std::unordered_map<RStateKey, std::uint32_t> index_;
    std::vector<RStateKey> keys_;
    std::vector<ActionMask> tried_;  // the r-actions tried in the r-state
    std::vector<Pair> pairs_;        // r-state index * actions + action
    std::vector<double> q_;          // the same layout
    std::vector<double> v_;          // per r-state: the largest Q of a tried pair (0: none)
    std::size_t transitions_ = 0;
};

inline std::uint32_t RModel::index(RStateKey s) {
    auto [it, fresh] = index_.try_emplace(s, static_cast<std::uint32_t>(keys_.size()));
    if (fresh) {
        keys_.push_back(s);
        tried_.push_back(0);
        v_.push_back(0.0);
        pairs_.resize(pairs_.size() + std::size_t(actions_));
        q_.resize(q_.size() + std::size_t(actions_), 0.0);
    }
    return it->second;
}

inline std::uint32_t RModel::record(RStateKey s, int a, double reward, bool ended, RStateKey next,
                                    ActionMask next_mask) {
    const std::uint32_t i = index(s);
    const std::uint32_t j = ended || !next_mask ? 0 : index(next);  // before the reference
    tried_[i] |= ActionMask{1} << a;
    Pair& p = pairs_[at(i, a)];
    ++p.n;
    ++transitions_;
    p.reward += reward;
    if (ended || !next_mask) return i;
    for (auto& [k, c] : p.next)
        if (k == j) {
            ++c;
            return i;
        }
    p.next.emplace_back(j, 1);
    return i;
}

inline double RModel::state_value(const std::vector<double>& q, std::uint32_t s) const {
    double best = 0;
    bool any = false;
    for (ActionMask m = tried_[s]; m; m &= m - 1) {
        const double v = q[at(s, std::countr_zero(m))];
        best = any ? std::max(best, v) : v;
        any = true;
    }
    return best;
}

inline double RModel::update(std::vector<double>& values, std::vector<double>& v, std::uint32_t s,
                             double gamma) const {
    double change = 0;
    for (ActionMask m = tried_[s]; m; m &= m - 1) {
        const int a = std::countr_zero(m);
        const Pair& p = pairs_[at(s, a)];
        double sum = p.reward;
        for (const auto& [j, c] : p.next) sum += gamma * double(c) * v[j];
        double& q = values[at(s, a)];
        const double updated = sum / double(p.n);
        change = std::max(change, std::abs(updated - q));
        q = updated;
    }
    v[s] = state_value(values, s);
    return change;
}

inline void RModel::sweep(std::vector<double>& values, std::vector<double>& v, double gamma,
                          int sweeps, double tolerance) const {
    for (int k = 0; k < sweeps; ++k) {
        double change = 0;
        for (std::uint32_t s = 0; s < keys_.size(); ++s)
            change = std::max(change, update(values, v, s, gamma));
        if (change <= tolerance) break;
    }
}

inline void RModel::sweep(const std::vector<std::uint32_t>& states, double gamma) {
    for (const std::uint32_t s : states) update(q_, v_, s, gamma);
}

inline int RModel::greedy(RStateKey s, ActionMask mask) const {
    const auto it = index_.find(s);
    if (it == index_.end()) return order_.first(mask);
    const ActionMask tried = tried_[it->second] & mask;
    if (!tried) return order_.first(mask);
    int best = -1;
    for (ActionMask m = tried; m; m &= m - 1) {
        const int a = std::countr_zero(m);
        const double v = q_[at(it->second, a)], b = best < 0 ? 0 : q_[at(it->second, best)];
        if (best < 0 || v > b || (v == b && order_.rank(a) < order_.rank(best))) best = a;
    }
    return best;
}

inline void RModel::publish(QTable& q, double gamma) const {
    std::vector<double> values = q_, v = v_;
    sweep(values, v, gamma, 10'000, 1e-9);
    for (std::uint32_t s = 0; s < keys_.size(); ++s)
        for (ActionMask m = tried_[s]; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            q.set(keys_[s], a, QEntry{values[at(s, a)], pairs_[at(s, a)].n});
        }
}

/// One episode of the model-based learner: epsilon-greedy on the model's values, every step
/// recorded, then one sweep (over the episode's r-states, last first, when
/// set.sweep_episode_only).
template <Domain D>
EpisodeResult model_episode(D& domain, RModel& model, const LearnerSettings& set, Rng& rng) {
    EpisodeResult result;
    std::vector<std::uint32_t> visited;
    auto s = domain.start(rng);
    RStateKey S = domain.rstate(s);
    ActionMask mask = domain.applicable(s);
    while (mask && result.steps < set.max_steps) {
        const int A = std::uniform_real_distribution<double>(0, 1)(rng) < set.epsilon
                          ? detail::random_action(mask, rng)
                          : model.greedy(S, mask);
        const auto st = domain.step(s, A, rng);
        ++result.steps;
        result.reward += st.reward;
        const RStateKey S2 = st.done ? 0 : domain.rstate(st.next);
        const ActionMask mask2 = st.done ? 0 : domain.applicable(st.next);
        const std::uint32_t i = model.record(S, A, st.reward, st.done, S2, mask2);
        if (set.sweep_episode_only) visited.push_back(i);
        if (st.done) {
            result.success = st.success;
            break;
        }
        s = st.next;
        S = S2;
        mask = mask2;
    }
    if (set.sweep_episode_only) {
        std::reverse(visited.begin(), visited.end());
        model.sweep(visited, set.gamma);
    } else {
        model.sweep(set.gamma);
    }
    return result;
}

}  // namespace rookie::learn
