#include "tablebase/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"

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

// The black position a white move of start w leads to, NoId for an illegal move.
std::uint32_t target_of(const PositionGraph& g, std::uint32_t w, Move m) {
    const auto moves = g.white_moves(w);
    const auto it = std::find(moves.begin(), moves.end(), m);
    if (it == moves.end()) return PositionGraph::NoId;
    return g.white_targets(w)[static_cast<std::size_t>(it - moves.begin())];
}
std::uint32_t target_of(const sized::SizedGraph& g, std::uint32_t w, sized::Move m) {
    return g.target(w, m);
}

// The policy's moves of starts [from, to) into s (whose begin already has the first offset).
template <class Graph, class Distribution, class Policy>
void tabulate_range(const Graph& g, const Policy& policy, std::uint32_t from, std::uint32_t to,
                    Support& s) {
    Distribution dist;
    for (std::uint32_t w = from; w < to; ++w) {
        const auto p = g.white_position(w);
        dist.clear();
        policy(p, dist);
        const double total = dist.total_weight();
        if (dist.empty() || !(total > 0))
            throw std::invalid_argument("the policy chose no move in " + to_fen(p));
        for (const auto& wm : dist) {
            const std::uint32_t b = target_of(g, w, wm.move);
            if (b == PositionGraph::NoId || !(wm.weight >= 0))
                throw std::invalid_argument("the policy chose the illegal move " + to_uci(wm.move) +
                                            " in " + to_fen(p));
            if (wm.weight == 0) continue;
            s.to.push_back(b);
            s.probability.push_back(wm.weight / total);
        }
        s.begin.push_back(static_cast<std::uint32_t>(s.to.size()));
    }
}

// The policy as a sparse matrix, computed by `threads` threads over consecutive blocks of
// starts (the policy must then be safe to call concurrently: the n x n ones are).
template <class Graph, class Distribution, class Policy>
Support tabulate(const Graph& g, const Policy& policy, unsigned threads = 1) {
    const std::uint32_t n = g.white_count();
    threads = std::max(1u, std::min(threads, n / 4096 + 1));
    std::vector<Support> parts(threads);
    std::vector<std::exception_ptr> errors(threads);
    auto run = [&](unsigned t) {
        const auto from = static_cast<std::uint32_t>(std::uint64_t{n} * t / threads);
        const auto to = static_cast<std::uint32_t>(std::uint64_t{n} * (t + 1) / threads);
        try {
            tabulate_range<Graph, Distribution>(g, policy, from, to, parts[t]);
        } catch (...) {
            errors[t] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
    Support s;
    s.begin.reserve(n + 1);
    s.begin.push_back(0);
    for (const Support& part : parts) {
        const auto offset = static_cast<std::uint32_t>(s.to.size());
        for (std::uint32_t b : part.begin) s.begin.push_back(offset + b);
        s.to.insert(s.to.end(), part.to.begin(), part.to.end());
        s.probability.insert(s.probability.end(), part.probability.begin(), part.probability.end());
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

template <class Graph>
Terminating terminating(const Graph& g, const Support& s, Defender defender) {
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

std::string_view defender_name(Defender d) {
    return d == Defender::Random ? "random" : "optimal";
}

template <class Graph, class Distribution, class Policy>
ExactEvaluation evaluate(const Graph& g, const Policy& policy, Defender defender,
                         unsigned threads = 1) {
    const Support s = tabulate<Graph, Distribution>(g, policy, threads);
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

}  // namespace

ExactEvaluation evaluate_exact(const PositionGraph& g, const MovePolicy& policy,
                               Defender defender) {
    return evaluate<PositionGraph, MoveDistribution>(g, policy, defender);
}

ExactEvaluation evaluate_exact(const sized::SizedGraph& g, const SizedMovePolicy& policy,
                               Defender defender) {
    return evaluate<sized::SizedGraph, SizedMoveDistribution>(
        g, policy, defender, std::max(1u, std::thread::hardware_concurrency()));
}

SizedMovePolicy sized_random_policy() {
    return [](const sized::Position& p, SizedMoveDistribution& out) {
        for (sized::Move m : legal_moves(p)) out.add(m);
    };
}

SizedMovePolicy sized_tablebase_policy(const sized::SizedTablebase& tb) {
    return [&tb](const sized::Position& p, SizedMoveDistribution& out) {
        for (sized::Move m : tb.best_moves(p)) out.add(m);
    };
}

std::string_view to_string(Defender d) {
    return defender_name(d);
}

std::vector<double> sized_expectimax_values(const sized::SizedGraph& g, int* sweeps) {
    const std::uint32_t nw = g.white_count(), nb = g.black_count();
    auto usable = [&](std::uint32_t b) {
        return !g.black_stalemated(b) && !g.black_can_take_rook(b);
    };
    // Each start's usable targets (a draw is infinitely bad: never chosen).
    std::vector<std::uint64_t> begin{0};
    std::vector<std::uint32_t> to;
    begin.reserve(nw + 1);
    for (std::uint32_t w = 0; w < nw; ++w) {
        const sized::Position p = g.white_position(w);
        for (sized::Move m : legal_moves(p)) {
            const std::uint32_t b = g.id(make_move(p, m));
            if (usable(b)) to.push_back(b);
        }
        begin.push_back(to.size());
    }
    std::vector<double> value(nw, 0.0), black(nb, 0.0);
    int sweep = 1;
    for (; sweep <= MaxSweeps; ++sweep) {
        for (std::uint32_t b = 0; b < nb; ++b) {
            if (g.black_mated(b) || !usable(b)) continue;
            double sum = 0;
            for (std::uint32_t w : g.black_targets(b)) sum += value[w];
            black[b] = sum / g.black_move_count(b);
        }
        double change = 0;
        for (std::uint32_t w = 0; w < nw; ++w) {
            double best = Infinite;
            for (std::uint64_t k = begin[w]; k < begin[w + 1]; ++k)
                best = std::min(best, black[to[k]]);
            const double v = 1 + best;
            change = std::max(change, std::abs(v - value[w]));
            value[w] = v;
        }
        if (change < Tolerance) break;
    }
    if (sweeps) *sweeps = sweep;
    return value;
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
