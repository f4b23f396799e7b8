#include "domains/krk/domain.hpp"

#include <bit>

#include "board/movegen.hpp"
#include "board/random_position.hpp"

namespace rookie::krk {

namespace {

// The k-th set bit of a mask, k uniform: the same draw for both implementations.
int pick_bit(std::uint64_t mask, learn::Rng& rng) {
    int k = std::uniform_int_distribution<int>(0, std::popcount(mask) - 1)(rng);
    for (;; mask &= mask - 1)
        if (k-- == 0) return std::countr_zero(mask);
}

std::size_t pick_index(std::size_t n, learn::Rng& rng) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

// The r-actions offered in p: applicable in its r-state and with a move.
template <class P>
learn::ActionMask offered(const P& p) {
    const BasicAnalysis<P> a = analyse(p);
    const RState st = krk::rstate(p, a);
    learn::ActionMask mask = 0;
    const auto& table = raction_table();
    for (int k = 0; k < RActionCount; ++k)
        if (krk::applicable(table[std::size_t(k)], st) &&
            !table[std::size_t(k)].moves_of(p, a).empty())
            mask |= learn::ActionMask{1} << k;
    return mask;
}

// One step from white-to-move p after `moves` white moves: one of the r-action's moves at
// random, then the defender's reply (`best` gives the longest-resistance replies).
template <class State, class P, class Best>
learn::Step<State> play(const P& p, int moves, int action, Defender defender, const Best& best,
                        learn::Rng& rng) {
    const BasicAnalysis<P> a = analyse(p);
    const auto own = raction_table()[std::size_t(action)].moves_of(p, a);
    // The move as a bit over legal_moves(p), as the table domain draws it.
    const auto legal = legal_moves(p);
    std::uint64_t mask = 0;
    for (std::size_t k = 0; k < legal.size(); ++k)
        if (own.contains(legal[k])) mask |= std::uint64_t{1} << k;
    const P after = make_move(p, legal[std::size_t(pick_bit(mask, rng))]);
    learn::Step<State> out;
    out.next = {after, moves + 1};
    const auto replies = legal_moves(after);
    if (replies.empty()) {
        out.done = true;
        out.success = in_check(after);
        out.reward = out.success ? MateReward : DrawReward;
        return out;
    }
    const auto reply =
        defender == Defender::Random ? replies[pick_index(replies.size(), rng)] : [&] {
            const auto longest = best(after);
            return longest[pick_index(longest.size(), rng)];
        }();
    const P next = make_move(after, reply);
    out.next = {next, moves + 1};
    if (!next.has_rook() || moves + 1 >= FiftyMoveLimit) {
        out.done = true;
        out.truncated = next.has_rook();
        out.reward = DrawReward;
    }
    return out;
}

}  // namespace

KrkState KrkDomain::start(learn::Rng& rng) const {
    return {random_position(rng, Color::White), 0};
}

learn::ActionMask KrkDomain::applicable(const State& s) const {
    return offered(s.position);
}

learn::Step<KrkState> KrkDomain::step(const State& s, int action, learn::Rng& rng) const {
    return play<KrkState>(
        s.position, s.moves, action, defender_,
        [&](const Position& p) { return tb_.best_moves(p); }, rng);
}

SizedKrkState SizedKrkDomain::start(learn::Rng& rng) const {
    return {sized::random_position(rng, tb_.size(), Color::White), 0};
}

learn::ActionMask SizedKrkDomain::applicable(const State& s) const {
    return offered(s.position);
}

learn::Step<SizedKrkState> SizedKrkDomain::step(const State& s, int action, learn::Rng& rng) const {
    return play<SizedKrkState>(
        s.position, s.moves, action, defender_,
        [&](const sized::Position& p) { return tb_.best_moves(p); }, rng);
}

KrkTables::KrkTables(const PositionGraph& graph, const Tablebase& tb) : graph_(graph) {
    const std::uint32_t nw = graph.white_count(), nb = graph.black_count();
    rstate_.resize(nw);
    applicable_.resize(nw);
    moves_.assign(std::size_t(nw) * RActionCount, 0);
    const auto& table = raction_table();
    for (std::uint32_t w = 0; w < nw; ++w) {
        const Position& p = graph.white_position(w);
        const Analysis a = analyse(p);
        const RState st = krk::rstate(p, a);
        rstate_[w] = st;
        const auto legal = graph.white_moves(w);
        for (int k = 0; k < RActionCount; ++k) {
            const auto& r = table[std::size_t(k)];
            if (!krk::applicable(r, st)) continue;
            const MoveList own = r.instantiate(p, a);
            std::uint32_t bits = 0;
            for (std::size_t j = 0; j < legal.size(); ++j)
                if (own.contains(legal[j])) bits |= 1u << j;
            moves_[std::size_t(w) * RActionCount + std::size_t(k)] = bits;
            if (bits) applicable_[w] |= learn::ActionMask{1} << k;
        }
    }
    reply_begin_.push_back(0);
    best_begin_.push_back(0);
    for (std::uint32_t b = 0; b < nb; ++b) {
        const Position& p = graph.black_position(b);
        auto id_after = [&](Move m) {
            return m.to() == p.white_rook ? PositionGraph::NoId : graph.id(make_move(p, m));
        };
        for (Move m : legal_moves(p)) reply_.push_back(id_after(m));
        for (Move m : tb.best_moves(p)) best_.push_back(id_after(m));
        reply_begin_.push_back(std::uint32_t(reply_.size()));
        best_begin_.push_back(std::uint32_t(best_.size()));
    }
}

KrkTableState KrkTableDomain::start(learn::Rng& rng) const {
    return {t_.graph().id(random_position(rng, Color::White)), 0};
}

learn::Step<KrkTableState> KrkTableDomain::step(const State& s, int action, learn::Rng& rng) const {
    return play_move(s, pick_bit(t_.moves(s.w, action), rng), rng);
}

learn::Step<KrkTableState> KrkTableDomain::play_move(const State& s, int k, learn::Rng& rng) const {
    const PositionGraph& g = t_.graph();
    const std::uint32_t b = g.white_targets(s.w)[std::size_t(k)];
    learn::Step<KrkTableState> out;
    out.next = {s.w, s.moves + 1};
    if (g.black_mated(b) || g.black_stalemated(b)) {
        out.done = true;
        out.success = g.black_mated(b);
        out.reward = out.success ? MateReward : DrawReward;
        return out;
    }
    const auto replies = defender_ == Defender::Random ? t_.replies(b) : t_.best_replies(b);
    const std::uint32_t w = replies[pick_index(replies.size(), rng)];
    if (w == PositionGraph::NoId || s.moves + 1 >= FiftyMoveLimit) {
        out.done = true;
        out.reward = DrawReward;
        out.truncated = w != PositionGraph::NoId;
        if (w != PositionGraph::NoId) out.next.w = w;
        return out;
    }
    out.next.w = w;
    return out;
}

}  // namespace rookie::krk
