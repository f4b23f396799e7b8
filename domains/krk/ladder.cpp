#include "domains/krk/ladder.hpp"

#include <algorithm>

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

}  // namespace rookie::krk
