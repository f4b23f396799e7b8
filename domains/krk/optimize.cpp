#include "domains/krk/optimize.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <set>

namespace rookie::krk {

namespace {

constexpr int AnyMove = RActionCount - 1;
constexpr double LoopCost = 1000;  // expected moves used for a start that may never end

// The r-action the policy plays in position w.
int choice(const KrkTables& t, const RSpacePolicy& policy, std::uint32_t w) {
    learn::ActionMask offered = t.applicable(w);
    const learn::ActionMask any = learn::ActionMask{1} << AnyMove;
    if (offered & ~any) offered &= ~any;
    const auto it = policy.find(t.rstate(w));
    if (it != policy.end() && (offered >> it->second & 1)) return it->second;
    return std::countr_zero(offered);  // the hand-made order's first offered r-action
}

}  // namespace

MovePolicy rspace_move_policy(const KrkTables& tables, const RSpacePolicy& policy) {
    return [&tables, policy](const Position& p, MoveDistribution& out) {
        const std::uint32_t w = tables.graph().id(p);
        const auto moves = tables.graph().white_moves(w);
        for (std::uint32_t bits = tables.moves(w, choice(tables, policy, w)); bits;
             bits &= bits - 1)
            out.add(moves[std::size_t(std::countr_zero(bits))]);
    };
}

OptimizeResult optimize_rspace(const KrkTables& t, Defender defender, int max_iterations,
                               const std::function<void(const OptimizeStep&)>& progress) {
    const PositionGraph& g = t.graph();
    const std::uint32_t nw = g.white_count(), nb = g.black_count();
    OptimizeResult out;
    RSpacePolicy policy;
    std::set<std::map<RState, int>> seen;
    out.best_mean = Infinite;

    for (int it = 1;; ++it) {
        const auto eval = evaluate_exact(g, rspace_move_policy(t, policy), defender);
        OptimizeStep step{it, eval.mean_white_moves, eval.forced_draw_starts, 0};
        const double objective = eval.forced_draw_starts ? Infinite : eval.mean_white_moves;
        if (objective < out.best_mean) {
            out.best_mean = objective;
            out.best = policy;
        }
        std::vector<double> e(nw);
        for (std::uint32_t w = 0; w < nw; ++w)
            e[w] = std::isfinite(eval.expected_moves[w]) ? eval.expected_moves[w] : LoopCost;

        // Expected white moves still to come after white's move, from each black position.
        std::vector<double> eb(nb, 0.0);
        for (std::uint32_t b = 0; b < nb; ++b) {
            if (g.black_mated(b) || g.black_stalemated(b)) continue;
            if (defender == Defender::Random) {
                double sum = 0;
                for (std::uint32_t w2 : t.replies(b))
                    sum += w2 == PositionGraph::NoId ? LoopCost : e[w2];
                eb[b] = sum / double(t.replies(b).size());
            } else {
                double worst = 0;
                for (std::uint32_t w2 : t.replies(b))
                    worst = std::max(worst, w2 == PositionGraph::NoId ? LoopCost : e[w2]);
                eb[b] = worst;
            }
        }
        auto q_value = [&](std::uint32_t w, int a) {
            const auto targets = g.white_targets(w);
            double sum = 0;
            int n = 0;
            for (std::uint32_t bits = t.moves(w, a); bits; bits &= bits - 1, ++n) {
                const std::uint32_t b = targets[std::size_t(std::countr_zero(bits))];
                sum += g.black_stalemated(b) ? LoopCost : eb[b];
            }
            return 1 + sum / n;
        };

        // Visits of each start under the policy from a uniform start: d = mu + P^T d.
        std::vector<double> d(nw, 1.0 / nw), next(nw);
        for (int sweep = 0; sweep < 300; ++sweep) {
            std::fill(next.begin(), next.end(), 1.0 / nw);
            for (std::uint32_t w = 0; w < nw; ++w) {
                const auto targets = g.white_targets(w);
                const std::uint32_t bits = t.moves(w, choice(t, policy, w));
                const double share = d[w] / std::popcount(bits);
                for (std::uint32_t m = bits; m; m &= m - 1) {
                    const std::uint32_t b = targets[std::size_t(std::countr_zero(m))];
                    const auto replies =
                        defender == Defender::Random ? t.replies(b) : t.best_replies(b);
                    if (g.black_mated(b) || g.black_stalemated(b) || replies.empty()) continue;
                    for (std::uint32_t w2 : replies)
                        if (w2 != PositionGraph::NoId) next[w2] += share / double(replies.size());
                }
            }
            double change = 0;
            for (std::uint32_t w = 0; w < nw; ++w)
                change = std::max(change, std::abs(next[w] - d[w]));
            d.swap(next);
            if (change < 1e-12) break;
        }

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
            const double fallback_q = q_value(w, fallback);
            auto& sc = score[s];
            for (learn::ActionMask m = candidates[s]; m; m &= m - 1) {
                const int a = std::countr_zero(m);
                sc[std::size_t(a)] +=
                    d[w] * ((t.applicable(w) >> a & 1) ? q_value(w, a) : fallback_q);
            }
        }
        RSpacePolicy improved = policy;
        for (const auto& [s, sc] : score) {
            const learn::ActionMask cands = candidates[s];
            if (!cands) continue;
            const auto current = policy.find(s);
            int best = current != policy.end() ? current->second : std::countr_zero(cands);
            if (!(cands >> best & 1)) best = std::countr_zero(cands);
            for (learn::ActionMask m = cands; m; m &= m - 1) {
                const int a = std::countr_zero(m);
                if (sc[std::size_t(a)] < sc[std::size_t(best)] - 1e-12) best = a;
            }
            const auto old = policy.find(s);
            const int was = old != policy.end() ? old->second : -1;
            if (best != was) {
                improved[s] = best;
                ++step.changed;
            }
        }
        out.steps.push_back(step);
        if (progress) progress(step);
        if (step.changed == 0) {
            out.ending = OptimizeResult::Ending::Converged;
            break;
        }
        std::map<RState, int> key(improved.begin(), improved.end());
        if (!seen.insert(key).second) {
            out.ending = OptimizeResult::Ending::Cycle;
            break;
        }
        if (it >= max_iterations) {
            out.ending = OptimizeResult::Ending::IterationLimit;
            break;
        }
        policy = std::move(improved);
    }
    return out;
}

}  // namespace rookie::krk
