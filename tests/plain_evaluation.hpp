#pragma once
// A reference for the exact evaluator (tablebase/evaluate.hpp), written the plain way it used
// to work: the policy as explicit rows of (black position, probability) from legal_moves, the
// forced draws by the nested fixpoint over the whole graph at once, then Gauss-Seidel sweeps
// over every position, black then white, until no value moves by 1e-14. Slow, and for small
// boards only; tests compare the evaluator, which solves the chain by components, to it.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "board/movegen.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie::testing {

struct PlainEvaluation {
    std::vector<double> expected_moves;  // per start; +inf where the game may never end
    std::vector<double> draw_probability;
    std::size_t forced_draw_starts = 0;
};

inline PlainEvaluation plain_evaluation(const sized::SizedGraph& g, const SizedMovePolicy& policy,
                                        Defender defender) {
    const bool optimal = defender == Defender::Optimal;
    const std::uint32_t nw = g.white_count(), nb = g.black_count();
    std::vector<std::vector<std::pair<std::uint32_t, double>>> rows(nw);
    for (std::uint32_t w = 0; w < nw; ++w) {
        const sized::Position p = g.white_position(w);
        SizedMoveDistribution dist;
        policy(p, dist);
        for (const auto& m : dist)
            if (m.weight > 0)
                rows[w].emplace_back(g.id(make_move(p, m.move)), m.weight / dist.total_weight());
    }
    auto drawing = [&](std::uint32_t b) {
        return g.black_stalemated(b) || g.black_can_take_rook(b);
    };

    // The starts that surely end (in mate, against the optimal defender): X safe, Y progress.
    std::vector<char> xw(nw, 1), xb(nb, 1);
    if (optimal)
        for (std::uint32_t b = 0; b < nb; ++b) xb[b] = !drawing(b);
    for (;;) {
        std::vector<char> yw(nw, 0), yb(nb, 0);
        for (bool changed = true; changed;) {
            changed = false;
            for (std::uint32_t b = 0; b < nb; ++b) {
                if (yb[b] || !xb[b]) continue;
                bool all_x = true, all_y = true, some_y = false;
                for (std::uint32_t w : g.black_targets(b)) {
                    all_x &= xw[w] != 0;
                    all_y &= yw[w] != 0;
                    some_y |= yw[w] != 0;
                }
                const bool ends_now = g.black_mated(b) || (!optimal && drawing(b));
                const bool in = optimal ? g.black_mated(b) || (!g.black_targets(b).empty() && all_y)
                                        : all_x && (ends_now || some_y);
                if (in) yb[b] = changed = true;
            }
            for (std::uint32_t w = 0; w < nw; ++w) {
                if (yw[w] || !xw[w]) continue;
                bool all_x = true, some_y = false;
                for (const auto& [b, q] : rows[w]) {
                    all_x &= xb[b] != 0;
                    some_y |= yb[b] != 0;
                }
                if (all_x && some_y) yw[w] = changed = true;
            }
        }
        if (yw == xw && yb == xb) break;
        xw = std::move(yw);
        xb = std::move(yb);
    }

    // E where the game ends, P (mate) everywhere, as evaluate.hpp defines them.
    std::vector<double> e(nw, 0.0), p(nw, 0.0), eb(nb, 0.0), pb(nb, 0.0);
    for (std::uint32_t w = 0; w < nw; ++w) {
        if (!xw[w]) e[w] = Infinite;
        if (optimal && xw[w]) p[w] = 1;
    }
    for (int sweep = 0; sweep < 1'000'000; ++sweep) {
        for (std::uint32_t b = 0; b < nb; ++b) {
            const auto next = g.black_targets(b);
            eb[b] = 0;
            pb[b] = g.black_mated(b) ? 1 : 0;
            if (g.black_mated(b) || (optimal && drawing(b))) continue;
            if (optimal) {
                pb[b] = 1;
                for (std::uint32_t w : next) {
                    eb[b] = std::max(eb[b], e[w]);
                    pb[b] = std::min(pb[b], p[w]);
                }
            } else if (g.black_move_count(b) > 0) {
                for (std::uint32_t w : next) {
                    eb[b] += e[w];
                    pb[b] += p[w];
                }
                eb[b] /= g.black_move_count(b);
                pb[b] /= g.black_move_count(b);
            }
        }
        double change = 0;
        for (std::uint32_t w = 0; w < nw; ++w) {
            double ev = 1, pv = 0;
            for (const auto& [b, q] : rows[w]) {
                ev += q * eb[b];
                pv += q * pb[b];
            }
            if (xw[w]) change = std::max(change, std::abs(ev - std::exchange(e[w], ev)));
            if (!(optimal && xw[w]))
                change = std::max(change, std::abs(pv - std::exchange(p[w], pv)));
        }
        if (change < 1e-14) break;
    }

    PlainEvaluation out;
    out.expected_moves = e;
    for (std::uint32_t w = 0; w < nw; ++w) {
        out.draw_probability.push_back(std::clamp(1 - p[w], 0.0, 1.0));
        out.forced_draw_starts += !xw[w];
    }
    return out;
}

}  // namespace rookie::testing
