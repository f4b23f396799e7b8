#include "domains/krk/diagnose.hpp"

#include <algorithm>
#include <bit>
#include <unordered_map>

#include "domains/krk/rspace_chain.hpp"

namespace rookie::krk {

namespace {

constexpr double Tie = 1e-9;  // Q-values this close are equally good

// The r-actions a policy over the r-space may play in w: those offered, any_move only where
// nothing else is.
template <class Tables>
learn::ActionMask playable(const Tables& t, std::uint32_t w) {
    const learn::ActionMask any = learn::ActionMask{1} << chain::AnyMove;
    const learn::ActionMask offered = t.applicable(w);
    return offered & ~any ? offered & ~any : offered;
}

// One start's Q-values: every r-action the r-state's positions offer (an r-action w does not
// offer counting w's fallback), and the best offered in w.
struct StartValues {
    std::array<double, RActionCount> q{};
    double best = 0;
    double best_move = 0;                // the best single move among the offered r-actions' moves
    learn::ActionMask best_actions = 0;  // those offered within Tie of the best

    // Whether playing a (its fallback where w does not offer it) is among the best.
    [[nodiscard]] bool serves(int a) const { return q[std::size_t(a)] <= best + Tie; }
};

template <class Tables>
StartValues start_values(const Tables& t, const std::vector<double>& eb, std::uint32_t w,
                         learn::ActionMask candidates) {
    StartValues v;
    const learn::ActionMask mine = playable(t, w);
    const double fallback = chain::q_value(t, eb, w, std::countr_zero(mine));
    v.best = fallback;
    v.best_move = fallback;
    std::uint64_t any = 0;  // every offered r-action's moves
    for (learn::ActionMask m = mine; m; m &= m - 1) {
        const int a = std::countr_zero(m);
        v.q[std::size_t(a)] = chain::q_value(t, eb, w, a);
        v.best = std::min(v.best, v.q[std::size_t(a)]);
        any |= t.moves(w, a);
    }
    const auto targets = t.white_targets(w);
    for (; any; any &= any - 1) {
        const std::uint32_t b = targets[std::size_t(std::countr_zero(any))];
        const double after = t.graph().black_stalemated(b) ? chain::LoopCost : eb[b];
        v.best_move = std::min(v.best_move, 1 + after);
    }
    for (learn::ActionMask m = candidates & ~mine; m; m &= m - 1)
        v.q[std::size_t(std::countr_zero(m))] = fallback;
    for (learn::ActionMask m = mine; m; m &= m - 1) {
        const int a = std::countr_zero(m);
        if (v.q[std::size_t(a)] <= v.best + Tie) v.best_actions |= learn::ActionMask{1} << a;
    }
    return v;
}

// The r-states' starts, and every r-action any of them offers (any_move only where nothing
// else ever is).
template <class Tables>
std::unordered_map<RState, std::vector<std::uint32_t>> starts_by_rstate(
    const Tables& t, std::unordered_map<RState, learn::ActionMask>& candidates) {
    std::unordered_map<RState, std::vector<std::uint32_t>> out;
    for (std::uint32_t w = 0; w < t.graph().white_count(); ++w) {
        out[t.rstate(w)].push_back(w);
        candidates[t.rstate(w)] |= playable(t, w);
    }
    const learn::ActionMask any = learn::ActionMask{1} << chain::AnyMove;
    for (auto& [s, mask] : candidates)
        if (mask & ~any) mask &= ~any;
    return out;
}

// The examples of one r-state: the start that loses most under a_S, the r-action it needs,
// and the most visited start that r-action does not serve and a_S does (where there is none:
// the most visited that r-action does not serve). One exists: were the other r-action among
// the best everywhere, it would beat a_S.
template <class Tables>
void pick_examples(const Tables& t, const std::vector<double>& eb, const std::vector<double>& d,
                   const std::vector<std::uint32_t>& starts, learn::ActionMask candidates,
                   RStateDiagnosis& r) {
    const int a = r.best_single;
    double worst = 0, most = -1;
    for (std::uint32_t w : starts) {
        const StartValues v = start_values(t, eb, w, candidates);
        const double loss = d[w] * (v.q[std::size_t(a)] - v.best);
        if (!v.serves(a) && loss > worst) {
            worst = loss;
            r.unserved_example = w;
            r.needed = std::countr_zero(v.best_actions);
        }
    }
    if (r.unserved_example == RStateDiagnosis::NoStart) return;
    for (int pass = 0; pass < 2 && r.served_example == RStateDiagnosis::NoStart; ++pass)
        for (std::uint32_t w : starts) {
            const StartValues v = start_values(t, eb, w, candidates);
            // Served by a_S and not by the other one; else not by the other one.
            const bool fits = !v.serves(r.needed) && (pass == 1 || v.serves(a));
            if (fits && d[w] > most) {
                most = d[w];
                r.served_example = w;
                r.served_by_single = v.serves(a);
            }
        }
}

}  // namespace

template <class Tables>
RSpaceDiagnosis diagnose_rspace(const Tables& t, const std::function<int(std::uint32_t)>& choose,
                                const std::vector<double>& optimum) {
    RSpaceDiagnosis out;
    const std::vector<double> eb = chain::black_values(t, optimum, Defender::Random);
    const std::vector<double> d = chain::occupancy(t, choose, Defender::Random);
    for (std::uint32_t w = 0; w < t.graph().white_count(); ++w) {
        out.policy_mean += d[w];  // every visit is one white move
        out.optimum_mean += optimum[w];
    }
    const double visits = out.policy_mean;
    out.optimum_mean /= double(t.graph().white_count());

    std::unordered_map<RState, learn::ActionMask> candidates;
    const auto by_state = starts_by_rstate(t, candidates);
    for (const auto& [s, starts] : by_state) {
        const learn::ActionMask cands = candidates[s];
        RStateDiagnosis r{.rstate = s, .positions = long(starts.size())};
        std::array<double, RActionCount> single{};  // the d-weighted sum of Q*(w, a)
        double best_sum = 0, move_sum = 0, most = -1, policy_sum = 0, optimum_sum = 0;
        for (std::uint32_t w : starts) {
            const StartValues v = start_values(t, eb, w, cands);
            const int a = choose(w);
            r.visit_share += d[w] / visits;
            best_sum += d[w] * v.best;
            move_sum += d[w] * v.best_move;
            policy_sum += d[w] * chain::q_value(t, eb, w, a);
            optimum_sum += d[w] * optimum[w];
            for (learn::ActionMask m = cands; m; m &= m - 1) {
                const int c = std::countr_zero(m);
                single[std::size_t(c)] += d[w] * v.q[std::size_t(c)];
            }
            for (learn::ActionMask m = v.best_actions; m; m &= m - 1)
                ++r.needed_by[std::size_t(std::countr_zero(m))];
            if (d[w] > most) {
                most = d[w];
                r.raction = a;
            }
        }
        r.best_single = std::countr_zero(cands);
        for (learn::ActionMask m = cands; m; m &= m - 1) {
            const int c = std::countr_zero(m);
            if (single[std::size_t(c)] < single[std::size_t(r.best_single)] - Tie)
                r.best_single = c;
        }
        double unserved_visits = 0;
        for (std::uint32_t w : starts) {
            const StartValues v = start_values(t, eb, w, cands);
            if (v.serves(r.best_single)) continue;
            ++r.unserved;
            unserved_visits += d[w];
        }
        const double single_sum = single[std::size_t(r.best_single)];
        r.vocabulary = best_sum - optimum_sum;
        r.coverage = move_sum - optimum_sum;
        r.instantiation = best_sum - move_sum;
        r.aliasing = single_sum - best_sum;
        r.choice = policy_sum - single_sum;
        r.cost = policy_sum - optimum_sum;
        r.unserved_share = r.visit_share > 0 ? unserved_visits / (r.visit_share * visits) : 0;
        if (r.unserved) pick_examples(t, eb, d, starts, cands, r);
        out.cost += r.cost;
        out.vocabulary += r.vocabulary;
        out.coverage += r.coverage;
        out.instantiation += r.instantiation;
        out.aliasing += r.aliasing;
        out.choice += r.choice;
        out.rstates_aliased += r.unserved > 0;
        out.unserved_starts += r.unserved;
        out.rstates.push_back(r);
    }
    std::sort(out.rstates.begin(), out.rstates.end(), [](const auto& a, const auto& b) {
        return a.cost != b.cost ? a.cost > b.cost : a.rstate < b.rstate;
    });
    out.q = [&t, eb](std::uint32_t w, int a) {
        return chain::q_value(t, eb, w,
                              (playable(t, w) >> a & 1) ? a : std::countr_zero(playable(t, w)));
    };
    return out;
}

template RSpaceDiagnosis diagnose_rspace(const KrkTables&, const std::function<int(std::uint32_t)>&,
                                         const std::vector<double>&);
template RSpaceDiagnosis diagnose_rspace(const SizedKrkTables&,
                                         const std::function<int(std::uint32_t)>&,
                                         const std::vector<double>&);

}  // namespace rookie::krk
