#include "tablebase/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"

namespace rookie {

namespace {

constexpr double Tolerance = 1e-10;  // on the estimated error of any value
constexpr int MaxSweeps = 100'000;

// The policy as a sparse matrix: for each start, the black positions it may lead to.
struct Support {
    std::vector<std::uint32_t> begin;
    std::vector<std::uint32_t> to;
    std::vector<double> probability;

    [[nodiscard]] std::size_t size(std::uint32_t w) const { return begin[w + 1] - begin[w]; }
};

Support tabulate(const PositionGraph& g, const MovePolicy& policy) {
    Support s;
    s.begin.reserve(g.white_count() + 1);
    s.begin.push_back(0);
    MoveDistribution dist;
    for (std::uint32_t w = 0; w < g.white_count(); ++w) {
        const Position& p = g.white_position(w);
        dist.clear();
        policy(p, dist);
        const double total = dist.total_weight();
        if (dist.empty() || !(total > 0))
            throw std::invalid_argument("the policy chose no move in " + to_fen(p));
        const auto moves = g.white_moves(w);
        const auto targets = g.white_targets(w);
        for (const WeightedMove& wm : dist) {
            const auto it = std::find(moves.begin(), moves.end(), wm.move);
            if (it == moves.end() || !(wm.weight >= 0))
                throw std::invalid_argument("the policy chose the illegal move " + to_uci(wm.move) +
                                            " in " + to_fen(p));
            if (wm.weight == 0) continue;
            s.to.push_back(targets[static_cast<std::size_t>(it - moves.begin())]);
            s.probability.push_back(wm.weight / total);
        }
        s.begin.push_back(static_cast<std::uint32_t>(s.to.size()));
    }
    return s;
}

// The starts (and black positions) from which the game ends with probability 1 — in mate
// against the optimal defender, in mate or a draw against the random one. A greatest fixpoint
// (the safe set X: never leave it) around a least one (Y: make progress towards the end):
//   white start in Y  <=>  every policy move stays in X and some move reaches Y;
//   black position in Y  <=>  random: every step stays in X and (it may end now, or some
//                             step reaches Y); optimal: it is mated, or it cannot draw now
//                             and every step reaches Y.
// X starts as everything (without drawing black positions against the optimal defender) and
// becomes Y until Y stops shrinking.
struct Terminating {
    std::vector<std::uint8_t> white, black;
};

Terminating terminating(const PositionGraph& g, const Support& s, Defender defender) {
    const bool optimal = defender == Defender::Optimal;
    auto may_end_now = [&](std::uint32_t b) {
        return g.black_mated(b) || g.black_stalemated(b) || g.black_can_take_rook(b);
    };
    Terminating x{std::vector<std::uint8_t>(g.white_count(), 1),
                  std::vector<std::uint8_t>(g.black_count(), 1)};
    if (optimal)
        for (std::uint32_t b = 0; b < g.black_count(); ++b)
            x.black[b] = !g.black_stalemated(b) && !g.black_can_take_rook(b);

    for (;;) {
        Terminating y{std::vector<std::uint8_t>(g.white_count(), 0),
                      std::vector<std::uint8_t>(g.black_count(), 0)};
        for (std::uint32_t b = 0; b < g.black_count(); ++b) {
            if (!x.black[b]) continue;
            if (optimal ? g.black_mated(b) : may_end_now(b)) {
                bool safe = true;
                for (std::uint32_t w : g.black_targets(b)) safe &= x.white[w] != 0;
                y.black[b] = safe;
            }
        }
        for (bool changed = true; changed;) {
            changed = false;
            for (std::uint32_t w = 0; w < g.white_count(); ++w) {
                if (y.white[w] || !x.white[w]) continue;
                bool safe = true, progress = false;
                for (std::uint32_t k = s.begin[w]; k < s.begin[w + 1]; ++k) {
                    safe &= x.black[s.to[k]] != 0;
                    progress |= y.black[s.to[k]] != 0;
                }
                if (safe && progress) y.white[w] = changed = true;
            }
            for (std::uint32_t b = 0; b < g.black_count(); ++b) {
                if (y.black[b] || !x.black[b]) continue;
                const auto next = g.black_targets(b);
                bool all_safe = true, all_progress = true, some_progress = false;
                for (std::uint32_t w : next) {
                    all_safe &= x.white[w] != 0;
                    all_progress &= y.white[w] != 0;
                    some_progress |= y.white[w] != 0;
                }
                const bool in = optimal ? !next.empty() && all_progress : all_safe && some_progress;
                if (in) y.black[b] = changed = true;
            }
        }
        if (y.white == x.white && y.black == x.black) return x;
        x = std::move(y);
    }
}

}  // namespace

std::string_view to_string(Defender d) {
    return d == Defender::Random ? "random" : "optimal";
}

double MoveDistribution::total_weight() const {
    double t = 0;
    for (const auto& m : *this) t += m.weight;
    return t;
}

Move MoveDistribution::sample(std::mt19937_64& rng) const {
    double r = std::uniform_real_distribution<double>(0, total_weight())(rng);
    for (const auto& m : *this) {
        if (r < m.weight) return m.move;
        r -= m.weight;
    }
    return moves_[size_ - 1].move;
}

ExactEvaluation evaluate_exact(const PositionGraph& g, const MovePolicy& policy,
                               Defender defender) {
    const Support s = tabulate(g, policy);
    const Terminating ends = terminating(g, s, defender);
    const bool optimal = defender == Defender::Optimal;
    const std::uint32_t nw = g.white_count(), nb = g.black_count();

    // Value iteration, Gauss-Seidel in id order (increasing DTM), on two quantities:
    //   E: expected white moves to the end of the game (only where the game surely ends);
    //   P: probability that the game ends in mate (least fixpoint from 0).
    // Against the optimal defender P is exactly 1 on the terminating set, and black there
    // maximises E; elsewhere black minimises P.
    std::vector<double> e(nw, 0.0), p(nw, 0.0), eb(nb, 0.0), pb(nb, 0.0);
    for (std::uint32_t w = 0; w < nw; ++w) {
        if (!ends.white[w]) e[w] = Infinite;
        if (optimal && ends.white[w]) p[w] = 1;
    }
    ExactEvaluation out;
    out.defender = defender;
    double previous = 0;
    for (out.sweeps = 1; out.sweeps <= MaxSweeps; ++out.sweeps) {
        for (std::uint32_t b = 0; b < nb; ++b) {
            const auto next = g.black_targets(b);
            if (g.black_mated(b)) {
                eb[b] = 0;
                pb[b] = 1;
                continue;
            }
            if (optimal) {
                if (g.black_stalemated(b) || g.black_can_take_rook(b)) {
                    eb[b] = 0;
                    pb[b] = 0;
                    continue;
                }
                double worst = 0, least = 1;
                for (std::uint32_t w : next) {
                    worst = std::max(worst, e[w]);
                    least = std::min(least, p[w]);
                }
                eb[b] = worst;
                pb[b] = least;
            } else {
                double esum = 0, psum = 0;
                for (std::uint32_t w : next) {
                    esum += e[w];
                    psum += p[w];
                }
                const double n = g.black_move_count(b);
                eb[b] = n > 0 ? esum / n : 0;
                pb[b] = n > 0 ? psum / n : 0;
            }
        }
        double change = 0;
        for (std::uint32_t w = 0; w < nw; ++w) {
            double ev = 1, pv = 0;
            for (std::uint32_t k = s.begin[w]; k < s.begin[w + 1]; ++k) {
                ev += s.probability[k] * eb[s.to[k]];
                pv += s.probability[k] * pb[s.to[k]];
            }
            if (ends.white[w]) {
                change = std::max(change, std::abs(ev - e[w]));
                e[w] = ev;
            }
            if (!(optimal && ends.white[w])) {
                change = std::max(change, std::abs(pv - p[w]));
                p[w] = pv;
            }
        }
        // Stop when the remaining error, estimated from the geometric rate at which the
        // changes shrink, is below the tolerance (not merely the last change).
        const double rate = previous > 0 ? std::min(change / previous, 0.999999) : 0.0;
        previous = change;
        if (change < Tolerance && change * rate / (1 - rate) < Tolerance) {
            out.converged = true;
            break;
        }
    }

    out.starts = nw;
    out.expected_moves = e;
    out.draw_probability.resize(nw);
    double sum = 0, sum_sq = 0, draws = 0;
    std::size_t finite = 0;
    for (std::uint32_t w = 0; w < nw; ++w) {
        out.draw_probability[w] = std::clamp(1 - p[w], 0.0, 1.0);
        draws += out.draw_probability[w];
        if (!ends.white[w]) {
            ++out.forced_draw_starts;
            continue;
        }
        if (out.draw_probability[w] < 1e-9) ++out.mates;
        ++finite;
        sum += e[w];
        sum_sq += e[w] * e[w];
        out.max_white_moves = std::max(out.max_white_moves, e[w]);
    }
    if (finite) {
        out.mean_white_moves = sum / double(finite);
        out.sd_white_moves = std::sqrt(
            std::max(0.0, sum_sq / double(finite) - out.mean_white_moves * out.mean_white_moves));
    }
    out.draw_probability_mean = draws / nw;
    return out;
}

MovePolicy random_policy() {
    return [](const Position& p, MoveDistribution& out) {
        for (Move m : legal_moves(p)) out.add(m);
    };
}

MovePolicy tablebase_policy(const Tablebase& tb) {
    return [&tb](const Position& p, MoveDistribution& out) {
        for (Move m : tb.best_moves(p)) out.add(m);
    };
}

// Minimising expected moves against the random king, with a draw as infinitely bad: white
// only considers moves after which black can neither take the rook nor is stalemated.
//   V(w) = 1 + min over those moves of U(b),   U(b) = 0 if mated, else the mean of V over
// black's replies. Value iteration from 0 converges upward to the optimum.
Expectimax::Expectimax(const PositionGraph& g)
    : graph_(&g), value_(g.white_count(), 0.0), black_value_(g.black_count(), 0.0) {
    auto usable = [&](std::uint32_t b) {
        return !g.black_stalemated(b) && !g.black_can_take_rook(b);
    };
    for (sweeps_ = 1; sweeps_ <= MaxSweeps; ++sweeps_) {
        for (std::uint32_t b = 0; b < g.black_count(); ++b) {
            if (g.black_mated(b) || !usable(b)) continue;
            double sum = 0;
            for (std::uint32_t w : g.black_targets(b)) sum += value_[w];
            black_value_[b] = sum / g.black_move_count(b);
        }
        double change = 0;
        for (std::uint32_t w = 0; w < g.white_count(); ++w) {
            double best = Infinite;
            for (std::uint32_t b : g.white_targets(w))
                if (usable(b)) best = std::min(best, black_value_[b]);
            const double v = 1 + best;
            change = std::max(change, std::abs(v - value_[w]));
            value_[w] = v;
        }
        if (change < Tolerance) break;
    }
}

MovePolicy Expectimax::policy() const {
    return [this](const Position& p, MoveDistribution& out) {
        const PositionGraph& g = *graph_;
        const std::uint32_t w = g.id(p);
        const auto moves = g.white_moves(w);
        const auto targets = g.white_targets(w);
        double best = Infinite;
        for (std::uint32_t b : targets)
            if (!g.black_stalemated(b) && !g.black_can_take_rook(b))
                best = std::min(best, black_value_[b]);
        for (std::size_t k = 0; k < moves.size(); ++k) {
            const std::uint32_t b = targets[k];
            if (!g.black_stalemated(b) && !g.black_can_take_rook(b) &&
                black_value_[b] <= best + 1e-9)
                out.add(moves[k]);
        }
    };
}

}  // namespace rookie
