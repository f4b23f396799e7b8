#include "domains/krk/ladder.hpp"

#include <algorithm>
#include <bit>
#include <memory>

#include "board/movegen.hpp"

namespace rookie::krk {

template <class P>
BasicPositionMoves<P>::BasicPositionMoves(const BasicKrkTableDomain<P>& d,
                                          const typename BoardTypes<P>::Graph& g)
    : d_(d), legal_(g.white_count()) {
    for (std::uint32_t w = 0; w < g.white_count(); ++w) {
        legal_[w] = std::uint8_t(legal_moves(g.white_position(w)).size());
        actions_ = std::max(actions_, int(legal_[w]));
    }
}

template class BasicPositionMoves<Position>;

MovePolicy position_move_policy(const learn::QTable& q, const PositionGraph& graph) {
    return [&q, &graph](const Position& p, MoveDistribution& out) {
        const auto moves = legal_moves(p);
        const std::uint32_t w = graph.id(p);
        const learn::ActionMask legal = (learn::ActionMask{1} << moves.size()) - 1;
        out.add(moves[std::size_t(q.greedy(w, legal))]);
    };
}

MovePolicy shielded_move_policy(const learn::QTable& q, const KrkTables& tables,
                                const Certificate& certificate) {
    // With no choice of its own, the shield plays the hand-made r-action's progressing moves.
    auto fallback = std::make_shared<const Shield>(
        tables, certificate, Choices(tables.graph().white_count(), {NoChoice, NoChoice, NoChoice}));
    return [&q, &tables, &certificate, fallback](const Position& p, MoveDistribution& out) {
        const auto& g = tables.graph();
        const std::uint32_t w = g.id(p);
        const auto moves = legal_moves(p);
        const learn::ActionMask legal = (learn::ActionMask{1} << moves.size()) - 1;
        const int bound = certificate.bound(w);
        auto progresses = [&](int k) {
            return certificate.after(g.id(make_move(p, moves[std::size_t(k)]))) < bound;
        };
        int k = q.greedy(w, legal);
        learn::ActionMask rest = 0;  // the other visited moves
        for (learn::ActionMask m = legal & ~(learn::ActionMask{1} << k); m; m &= m - 1)
            if (q.entry(w, std::countr_zero(m)).visits) rest |= m & -m;
        for (int tried = 0; tried < 3; ++tried) {
            if (progresses(k)) {
                out.add(moves[std::size_t(k)]);
                return;
            }
            if (!rest) break;
            k = q.greedy(w, rest);
            rest &= ~(learn::ActionMask{1} << k);
        }
        fallback->moves(w, bound, out);
    };
}

}  // namespace rookie::krk
