#include "domains/krk/domain.hpp"

#include <bit>

#include "board/movegen.hpp"

namespace rookie::krk {

namespace {

// One of n choices, uniformly: every draw of both implementations on both boards.
int pick_of(int n, learn::Rng& rng) {
    return std::uniform_int_distribution<int>(0, n - 1)(rng);
}

// The k-th set bit of a mask, k uniform: the same draw for both implementations.
int pick_bit(std::uint64_t mask, learn::Rng& rng) {
    int k = pick_of(std::popcount(mask), rng);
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

template <class P>
typename BasicKrkDomain<P>::State BasicKrkDomain<P>::start(learn::Rng& rng) const {
    return {BoardTypes<P>::random_start(rng, tb_.size()), 0};
}

template <class P>
learn::ActionMask BasicKrkDomain<P>::applicable(const State& s) const {
    return offered(s.position);
}

template <class P>
learn::Step<typename BasicKrkDomain<P>::State> BasicKrkDomain<P>::step(const State& s, int action,
                                                                       learn::Rng& rng) const {
    return play<State>(
        s.position, s.moves, action, defender_, [&](const P& p) { return tb_.best_moves(p); }, rng);
}

template <class P>
KrkTableState BasicKrkTableDomain<P>::start(learn::Rng& rng) const {
    const auto& g = t_.graph();
    if (black_) black_->begin_game();
    return {g.id(BoardTypes<P>::random_start(rng, g.size())), 0};
}

template <class P>
learn::Step<KrkTableState> BasicKrkTableDomain<P>::step(const State& s, int action,
                                                        learn::Rng& rng) const {
    const std::uint64_t bits = t_.moves(s.w, action);
    // The tables keep any_move's moves only where nothing else is offered; elsewhere its
    // moves are every legal move, drawn as the computing domain draws them.
    if (!bits)
        return play_move(s, pick_of(int(legal_moves(t_.graph().white_position(s.w)).size()), rng),
                         rng);
    return after_white(s, t_.white_targets(s.w)[std::size_t(pick_bit(bits, rng))], rng);
}

template <class P>
learn::Step<KrkTableState> BasicKrkTableDomain<P>::play_move(const State& s, int k,
                                                             learn::Rng& rng) const {
    const auto& g = t_.graph();
    const P p = g.white_position(s.w);
    return after_white(s, g.id(make_move(p, legal_moves(p)[std::size_t(k)])), rng);
}

template <class P>
learn::Step<KrkTableState> BasicKrkTableDomain<P>::after_white(const State& s, std::uint32_t b,
                                                               learn::Rng& rng) const {
    constexpr std::uint32_t NoId = BasicKrkTables<P>::NoId;
    const auto& g = t_.graph();
    learn::Step<KrkTableState> out;
    out.next = {s.w, s.moves + 1};
    if (g.black_mated(b) || g.black_stalemated(b)) {
        out.done = true;
        out.success = g.black_mated(b);
        out.reward = out.success ? MateReward : DrawReward;
        if (black_) black_->white_ended(s.w, b, out.success);
        return out;
    }
    const auto replies = defender_ == Defender::Random ? t_.replies(b) : t_.best_replies(b);
    const std::uint32_t w = black_ ? black_->reply(s.w, b, t_.replies(b), rng)
                                   : replies[pick_index(replies.size(), rng)];
    if (w == NoId || s.moves + 1 >= FiftyMoveLimit) {
        out.done = true;
        out.reward = DrawReward;
        out.truncated = w != NoId;
        if (w != NoId) out.next.w = w;
        return out;
    }
    out.next.w = w;
    return out;
}

template class BasicKrkDomain<Position>;
template class BasicKrkDomain<sized::Position>;
template class BasicKrkTableDomain<Position>;
template class BasicKrkTableDomain<sized::Position>;

}  // namespace rookie::krk
