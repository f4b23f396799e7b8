#pragma once
// A policy that the played games prove to reach the goal against any opponent (issue 28):
// the worst case over what the games showed, knowing no chess.
//
// The model records, for every (r-state, r-action) pair tried, every outcome its steps had:
// the goal, a failure (for KRK a draw: the rook taken, stalemate), or the next r-state. Over
// those outcomes, the worst-case number of steps to the goal is the least fixpoint
//     W(goal) = 0,  W(failure) = inf,
//     W(s) = min over the pairs (s, a) of  max over their outcomes o of 1 + W(o),
// infinite for an r-state no pair of which is proven (and for one only ever reached). Where W(s)
// is finite, the safe r-actions are those whose every outcome has a smaller W: an opponent can
// then only lead a game down W, to the goal in at most W(s) steps, whatever it does, as long as
// the outcomes the games showed are all there are. Among the safe r-actions the policy plays the
// one of greatest Q (the learner's own values, against the opponents it met): safe first, then
// fast. An r-state where W is infinite keeps the learner's choice.
//
// What the games did not show is not in the model: a step whose outcome was never seen can
// still lead outside it, which is why the claim is checked afterwards, exactly (for KRK by
// tablebase/evaluate.hpp against the optimal defender).

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "rl/domain.hpp"
#include "rl/qtable.hpp"

namespace rookie::learn {

class WorstCaseModel {
  public:
    static constexpr int Unproven = std::numeric_limits<int>::max();

    /// One step: in r-state s r-action a reached the goal, failed, or went on to r-state next.
    void record_goal(RStateKey s, int a) { pair(s, a).goal = true; }
    void record_failure(RStateKey s, int a) { pair(s, a).failure = true; }
    void record_next(RStateKey s, int a, RStateKey next) {
        auto& n = pair(s, a).next;
        if (std::find(n.begin(), n.end(), next) == n.end()) n.push_back(next);
    }

    /// W over every r-state recorded as a source (Unproven: infinite).
    [[nodiscard]] std::unordered_map<RStateKey, int> worst_case() const {
        std::unordered_map<RStateKey, int> w;
        for (const auto& [s, row] : rows_) w[s] = Unproven;
        const auto of = [&](RStateKey s) {
            const auto it = w.find(s);
            return it == w.end() ? Unproven : it->second;
        };
        for (bool changed = true; changed;) {
            changed = false;
            for (const auto& [s, row] : rows_) {
                int best = of(s);
                for (const auto& [a, p] : row) best = std::min(best, bound(p, of));
                if (best < of(s)) {
                    w[s] = best;
                    changed = true;
                }
            }
        }
        return w;
    }

    /// The safe r-actions of r-state s given W (none where W(s) is infinite).
    [[nodiscard]] ActionMask safe(RStateKey s,
                                  const std::unordered_map<RStateKey, int>& w) const {
        const auto it = rows_.find(s);
        const auto ws = w.find(s);
        if (it == rows_.end() || ws == w.end() || ws->second == Unproven) return 0;
        const auto of = [&](RStateKey x) {
            const auto i = w.find(x);
            return i == w.end() ? Unproven : i->second;
        };
        ActionMask out = 0;
        for (const auto& [a, p] : it->second) {
            bool ok = !p.failure;
            for (RStateKey n : p.next) ok &= of(n) < ws->second;
            if (ok) out |= ActionMask{1} << a;
        }
        return out;
    }

    /// The learner's Q-table with, in every proven r-state, the unsafe r-actions' values set
    /// far below any other (so its greedy choice is the safe r-action of greatest Q). Returns
    /// the number of proven r-states.
    std::size_t restrict_to_safe(QTable& q, int actions) const {
        const auto w = worst_case();
        std::size_t proven = 0;
        for (const auto& [s, row] : rows_) {
            const ActionMask ok = safe(s, w);
            if (!ok) continue;
            ++proven;
            for (int a = 0; a < actions; ++a)
                if (!(ok >> a & 1)) q.at(s, a).q = -1e9;
        }
        return proven;
    }

    [[nodiscard]] std::size_t rstates() const { return rows_.size(); }

  private:
    struct Pair {
        bool goal = false, failure = false;
        std::vector<RStateKey> next;
    };
    Pair& pair(RStateKey s, int a) { return rows_[s][a]; }
    template <class Of>
    static int bound(const Pair& p, const Of& of) {
        if (p.failure) return Unproven;
        int worst = p.goal ? 1 : 0;
        for (RStateKey n : p.next) {
            const int v = of(n);
            if (v == Unproven) return Unproven;
            worst = std::max(worst, v + 1);
        }
        return worst == 0 ? Unproven : worst;
    }

    std::unordered_map<RStateKey, std::unordered_map<int, Pair>> rows_;
};

/// A domain that records every step of another into a WorstCaseModel, unchanged otherwise.
template <Domain D>
class WorstCaseRecording {
  public:
    using State = typename D::State;
    WorstCaseRecording(D& inner, WorstCaseModel& model) : d_(inner), m_(model) {}
    [[nodiscard]] int action_count() const { return d_.action_count(); }
    [[nodiscard]] State start(Rng& rng) const { return d_.start(rng); }
    [[nodiscard]] RStateKey rstate(const State& s) const { return d_.rstate(s); }
    [[nodiscard]] ActionMask applicable(const State& s) const { return d_.applicable(s); }
    [[nodiscard]] Step<State> step(const State& s, int a, Rng& rng) const {
        Step<State> out = d_.step(s, a, rng);
        const RStateKey from = d_.rstate(s);
        if (out.success)
            m_.record_goal(from, a);
        else if (out.done && !out.truncated)
            m_.record_failure(from, a);
        else
            m_.record_next(from, a, d_.rstate(out.next));
        return out;
    }

  private:
    D& d_;
    WorstCaseModel& m_;
};

}  // namespace rookie::learn
