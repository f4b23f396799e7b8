#include "domains/krk/shield.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "domains/krk/learned.hpp"
#include "ractions/ractions.hpp"

namespace rookie::krk {

namespace {

// The hand-made strategy's r-action in start w: the first applicable one with a move (the
// tables offer an r-action only where it has one).
template <class P>
int manual_in(const BasicKrkTables<P>& t, std::uint32_t w) {
    return std::countr_zero(t.applicable(w));
}

}  // namespace

template <class P>
Choices learned_choices(const learn::QTable& q, const BasicKrkTables<P>& tables, QRows rows) {
    Choices out(tables.graph().white_count());
    const learn::ActionMask any = learn::ActionMask{1} << (RActionCount - 1);
    for (std::uint32_t w = 0; w < out.size(); ++w) {
        out[w] = {NoChoice, NoChoice, NoChoice};
        out[w][0] = std::uint8_t(learned_choice(q, tables, w, rows));
        const learn::RStateKey s = rows == QRows::RStates ? tables.rstate(w) : w;
        learn::ActionMask rest = 0;
        for (learn::ActionMask m = tables.applicable(w) & ~any; m; m &= m - 1)
            if (const int a = std::countr_zero(m); a != out[w][0] && q.entry(s, a).visits)
                rest |= m & -m;
        for (std::size_t rank = 1; rank < out[w].size() && rest; ++rank) {
            const int a = q.greedy(s, rest);
            out[w][rank] = std::uint8_t(a);
            rest &= ~(learn::ActionMask{1} << a);
        }
    }
    return out;
}

namespace {

template <class P>
ManualTargets manual_targets(const BasicKrkTables<P>& tables) {
    const auto& g = tables.graph();
    ManualTargets out;
    out.begin.reserve(std::size_t(g.white_count()) + 1);
    for (std::uint32_t w = 0; w < g.white_count(); ++w) {
        const auto targets = tables.white_targets(w);
        for (std::uint64_t bits = tables.moves(w, manual_in(tables, w)); bits; bits &= bits - 1)
            out.to.push_back(targets[std::size_t(std::countr_zero(bits))]);
        out.begin.push_back(std::uint32_t(out.to.size()));
    }
    return out;
}

}  // namespace

template <class P>
Certificate::Certificate(const BasicKrkTables<P>& tables)
    : Certificate(tables.graph(), manual_targets(tables)) {}

// A least fixpoint, by sweeps from "unproven" everywhere: after n sweeps every start from which
// white forces mate in at most n moves (with the hand-made r-action's moves, against any
// defender) has its exact bound, and a start never reached stays unproven.
Certificate::Certificate(const BlackSide& g, const ManualTargets& manual) {
    const std::size_t nw = manual.begin.size() - 1;
    bound_.assign(nw, Unproven);
    after_.assign(g.black_count(), Unproven);
    for (std::uint32_t b = 0; b < after_.size(); ++b)
        if (g.black_mated(b)) after_[b] = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t w = 0; w < nw; ++w) {
            int best = Unproven;
            for (std::uint32_t k = manual.begin[w]; k < manual.begin[w + 1]; ++k)
                best = std::min(best, after_[manual.to[k]]);
            if (best != Unproven && best + 1 < bound_[w]) {
                bound_[w] = best + 1;
                changed = true;
            }
        }
        for (std::uint32_t b = 0; b < after_.size(); ++b) {
            if (g.black_mated(b) || g.black_stalemated(b) || g.black_can_take_rook(b)) continue;
            int worst = 0;
            for (std::uint32_t w : g.black_targets(b)) worst = std::max(worst, bound_[w]);
            if (worst < after_[b]) {
                after_[b] = worst;
                changed = true;
            }
        }
    }
    long sum = 0;
    for (int v : bound_) {
        if (v == Unproven)
            throw std::logic_error("the hand-made strategy does not force mate from every start");
        max_bound_ = std::max(max_bound_, v);
        sum += v;
    }
    mean_bound_ = bound_.empty() ? 0 : double(sum) / double(bound_.size());
}

namespace {

// Every start of the n x n graph analysed once: the black positions its hand-made r-action's
// moves lead to.
ManualTargets manual_targets(const sized::SizedGraph& g) {
    ManualTargets out;
    out.begin.reserve(std::size_t(g.white_count()) + 1);
    const auto& table = raction_table();
    for (std::uint32_t w = 0; w < g.white_count(); ++w) {
        const sized::Position p = g.white_position(w);
        const SizedAnalysis a = analyse(p);
        const int manual = manual_choice(p, a, rstate(p, a));
        for (sized::Move m : table[std::size_t(manual)].moves_of(p, a))
            out.to.push_back(g.target(w, m));
        out.begin.push_back(std::uint32_t(out.to.size()));
    }
    return out;
}

// The r-actions the shield tries in p, best first: the learned choice, then the next two by Q
// among the visited pairs offered (any_move never), then the hand-made one (learned_choices).
std::array<int, 4> sized_choices(const learn::QTable& q, const sized::Position& p,
                                 const SizedAnalysis& a, RState s) {
    std::array<int, 4> out{NoChoice, NoChoice, NoChoice, manual_choice(p, a, s)};
    out[0] = learned_choice(q, p, a, s);
    const auto& table = raction_table();
    learn::ActionMask rest = 0;
    for (int k = 0; k + 1 < RActionCount; ++k)
        if (k != out[0] && applicable(table[std::size_t(k)], s) && q.entry(s, k).visits &&
            !table[std::size_t(k)].moves_of(p, a).empty())
            rest |= learn::ActionMask{1} << k;
    for (std::size_t rank = 1; rank < 3 && rest; ++rank) {
        out[rank] = q.greedy(s, rest);
        rest &= ~(learn::ActionMask{1} << out[rank]);
    }
    return out;
}

}  // namespace

SizedProgressShield::SizedProgressShield(const sized::SizedGraph& graph)
    : graph_(graph), certificate_(graph, manual_targets(graph)) {}

SizedMovePolicy SizedProgressShield::policy(const learn::QTable& q) const {
    return [this, &q](const sized::Position& p, SizedMoveDistribution& out) {
        const std::uint32_t w = graph_.id(p);
        const int budget = certificate_.bound(w);
        const SizedAnalysis a = analyse(p);
        for (const int c : sized_choices(q, p, a, rstate(p, a))) {
            if (c == NoChoice) continue;
            for (sized::Move m : raction_table()[std::size_t(c)].moves_of(p, a))
                if (certificate_.after(graph_.target(w, m)) < budget) out.add(m);
            if (!out.empty()) return;
        }
        throw std::logic_error("the hand-made r-action has no move within the start's bound");
    };
}

template <class P>
BasicShield<P>::BasicShield(const Tables& tables, const Certificate& certificate, Choices choices)
    : tables_(tables), certificate_(certificate), choices_(std::move(choices)) {
    if (choices_.size() != tables.graph().white_count())
        throw std::invalid_argument("a shield needs one choice per start");
}

template <class P>
ShieldChoice BasicShield<P>::choose(std::uint32_t w, int budget) const {
    const auto targets = tables_.white_targets(w);
    auto within = [&](int action) {
        std::uint64_t kept = 0;
        for (std::uint64_t bits = tables_.moves(w, action); bits; bits &= bits - 1)
            if (certificate_.after(targets[std::size_t(std::countr_zero(bits))]) < budget)
                kept |= bits & -bits;
        return kept;
    };
    for (std::uint8_t c : choices_[w]) {
        if (c == NoChoice) continue;
        if (const std::uint64_t kept = within(c)) return {c, c != choices_[w][0], kept};
    }
    const int manual = manual_in(tables_, w);
    const std::uint64_t kept = within(manual);
    if (!kept) throw std::logic_error("the shield's budget fell below the start's bound");
    return {manual, true, kept};
}

template <class P>
ShieldChoice BasicShield<P>::moves(std::uint32_t w, int budget, Distribution& out) const {
    const ShieldChoice c = choose(w, budget);
    const auto moves = tables_.white_moves(w);
    out.clear();
    for (std::uint64_t bits = c.moves; bits; bits &= bits - 1)
        out.add(moves[std::size_t(std::countr_zero(bits))]);
    return c;
}

template <class P>
ShieldChoice BasicShieldedGame<P>::moves(const P& p, Distribution& out) {
    const auto& g = shield_.tables().graph();
    const std::uint32_t w = g.id(p);
    bool follows = false;
    for (std::uint32_t b : targets_) {
        const auto next = g.black_targets(b);
        follows |= std::find(next.begin(), next.end(), w) != next.end();
    }
    int budget = shield_.certificate().bound(w);
    if (memory_ == ShieldMemory::Budget && start_ != BasicKrkTables<P>::NoId && follows)
        budget = std::max(budget, budget_ - 1);
    last_ = shield_.moves(w, budget, out);
    start_ = w;
    budget_ = budget;
    targets_.clear();
    const auto targets = shield_.tables().white_targets(w);
    for (std::uint64_t bits = last_.moves; bits; bits &= bits - 1)
        targets_.push_back(targets[std::size_t(std::countr_zero(bits))]);
    return last_;
}

namespace {

// Expected white moves to the end (E), probability of a draw (D) and expected overrides (O).
struct Outlook {
    double e = 0, d = 0, o = 0;
};

// Black to move in b, the white starts after it valued by `next`: the random defender's mean
// (the capture of the rook a draw), or the optimal defender's draw where it can, else its
// longest expected game.
Outlook black_outlook(const BlackSide& g, std::uint32_t b, Defender defender,
                      const std::vector<Outlook>& next) {
    if (g.black_mated(b)) return {};
    if (g.black_stalemated(b)) return {.e = 0, .d = 1, .o = 0};
    const bool takes = g.black_can_take_rook(b);
    if (defender == Defender::Optimal) {
        if (takes) return {.e = 0, .d = 1, .o = 0};
        Outlook worst{.e = -1, .d = 0, .o = 0};
        for (std::uint32_t w : g.black_targets(b))
            if (next[w].d > worst.d || (next[w].d == worst.d && next[w].e > worst.e))
                worst = next[w];
        return worst;
    }
    Outlook sum{.e = 0, .d = takes ? 1.0 : 0.0, .o = 0};
    for (std::uint32_t w : g.black_targets(b)) {
        sum.e += next[w].e;
        sum.d += next[w].d;
        sum.o += next[w].o;
    }
    const double n = g.black_move_count(b);  // the capture of the rook included
    return {.e = sum.e / n, .d = sum.d / n, .o = sum.o / n};
}

}  // namespace

// Layer by layer in the budget: a start with budget B moves to black positions whose replies
// are evaluated with budget B - 1 (memoryless: with their own bounds, all below B), so every
// value is computed once from values already final, with no iteration and no tolerance.
template <class P>
ExactEvaluation evaluate_shielded(const BasicShield<P>& shield, Defender defender,
                                  ShieldMemory memory, std::vector<double>* overrides) {
    const Certificate& cert = shield.certificate();
    const auto& g = shield.tables().graph();
    const std::uint32_t nw = g.white_count();
    const bool budgeted = memory == ShieldMemory::Budget;
    // Budget memory: `below` holds layer B - 1 while `layer` receives layer B. Memoryless:
    // `own` holds each start's value at its own bound.
    std::vector<Outlook> below(budgeted ? nw : 0), layer(budgeted ? nw : 0), own(budgeted ? 0 : nw),
        start(nw);
    for (int budget = 1; budget <= cert.max_bound(); ++budget) {
        const std::vector<Outlook>& next = budgeted ? below : own;
        std::vector<Outlook>& here = budgeted ? layer : own;
        for (std::uint32_t w = 0; w < nw; ++w) {
            const int bound = cert.bound(w);
            if (budgeted ? bound > budget : bound != budget) continue;
            const ShieldChoice c = shield.choose(w, budget);
            const auto targets = shield.tables().white_targets(w);
            const double weight = 1.0 / std::popcount(c.moves);  // uniformly among its moves
            Outlook v{.e = 1, .d = 0, .o = c.overridden ? 1.0 : 0.0};
            for (std::uint64_t bits = c.moves; bits; bits &= bits - 1) {
                const Outlook after =
                    black_outlook(g, targets[std::size_t(std::countr_zero(bits))], defender, next);
                v.e += weight * after.e;
                v.d += weight * after.d;
                v.o += weight * after.o;
            }
            here[w] = v;
            if (bound == budget) start[w] = v;
        }
        if (budgeted) std::swap(below, layer);
    }

    ExactEvaluation out;
    out.defender = defender;
    out.starts = nw;
    out.expected_moves.resize(nw);
    out.draw_probability.resize(nw);
    if (overrides) overrides->resize(nw);
    double sum = 0, sum_sq = 0, draws = 0;
    for (std::uint32_t w = 0; w < nw; ++w) {
        const Outlook& v = start[w];
        out.expected_moves[w] = v.e;
        out.draw_probability[w] = v.d;
        if (overrides) (*overrides)[w] = v.o;
        draws += v.d;
        if (v.d < 1e-9) ++out.mates;
        sum += v.e;
        sum_sq += v.e * v.e;
        out.max_white_moves = std::max(out.max_white_moves, v.e);
    }
    out.mean_white_moves = nw ? sum / nw : 0;
    out.sd_white_moves =
        nw ? std::sqrt(std::max(0.0, sum_sq / nw - out.mean_white_moves * out.mean_white_moves))
           : 0;
    out.draw_probability_mean = nw ? draws / nw : 0;
    out.sweeps = cert.max_bound();  // one pass per budget
    out.converged = true;
    return out;
}

// Both boards (as Stockfish instantiates generate<Type> at the end of src/movegen.cpp).
template Certificate::Certificate(const KrkTables&);
template Certificate::Certificate(const SizedKrkTables&);
template Choices learned_choices(const learn::QTable&, const KrkTables&, QRows);
template Choices learned_choices(const learn::QTable&, const SizedKrkTables&, QRows);
template class BasicShield<Position>;
template class BasicShield<sized::Position>;
template class BasicShieldedGame<Position>;
template class BasicShieldedGame<sized::Position>;
template ExactEvaluation evaluate_shielded(const Shield&, Defender, ShieldMemory,
                                           std::vector<double>*);
template ExactEvaluation evaluate_shielded(const SizedShield&, Defender, ShieldMemory,
                                           std::vector<double>*);

}  // namespace rookie::krk
