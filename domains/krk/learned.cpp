#include "domains/krk/learned.hpp"

#include <bit>

#include "ractions/ractions.hpp"

namespace rookie::krk {

template <class P>
int learned_choice(const learn::QTable& q, const BasicKrkTables<P>& tables, std::uint32_t w,
                   QRows rows) {
    learn::ActionMask offered = tables.applicable(w);
    const learn::ActionMask any = learn::ActionMask{1} << (RActionCount - 1);
    if (offered & ~any) offered &= ~any;
    const learn::RStateKey s = rows == QRows::RStates ? tables.rstate(w) : w;
    return q.seen(s) ? q.greedy(s, offered) : q.order().first(offered);
}

template <class P>
int learned_choice(const learn::QTable& q, const P& p, const BasicAnalysis<P>& a, RState s) {
    const auto& table = raction_table();
    if (q.seen(s)) {
        learn::ActionMask offered = 0;
        for (int k = 0; k < RActionCount; ++k)
            if (applicable(table[std::size_t(k)], s) &&
                !table[std::size_t(k)].moves_of(p, a).empty())
                offered |= learn::ActionMask{1} << k;
        // any_move is there for exploration (every primitive move stays reachable); the
        // greedy policy plays it only when nothing else is offered.
        const learn::ActionMask any = learn::ActionMask{1} << (RActionCount - 1);
        if (offered & ~any) offered &= ~any;
        if (offered) return q.greedy(s, offered);
    }
    if (q.order().identity()) return manual_choice(p, a, s);
    // Without the hand-made order (a shuffled prior): the first r-action in the table's
    // order that is applicable and has a move, any_move only when nothing else is.
    for (int k : q.order().sequence(RActionCount - 1))
        if (applicable(table[std::size_t(k)], s) && !table[std::size_t(k)].moves_of(p, a).empty())
            return k;
    return manual_choice(p, a, s);
}

template int learned_choice(const learn::QTable&, const KrkTables&, std::uint32_t, QRows);
template int learned_choice(const learn::QTable&, const SizedKrkTables&, std::uint32_t, QRows);
template int learned_choice(const learn::QTable&, const Position&, const Analysis&, RState);
template int learned_choice(const learn::QTable&, const sized::Position&, const SizedAnalysis&,
                            RState);

SizedMovePolicy sized_learned_policy(const learn::QTable& q) {
    return [&q](const sized::Position& p, SizedMoveDistribution& out) {
        const SizedAnalysis a = analyse(p);
        const RState s = rstate(p, a);
        const int choice = learned_choice(q, p, a, s);
        for (sized::Move m : raction_table()[std::size_t(choice)].moves_of(p, a)) out.add(m);
    };
}

namespace {

// The learned policy's moves in p on either board, read from the tables.
template <class P, class Distribution>
void add_learned_moves(const learn::QTable& q, const BasicKrkTables<P>& tables, QRows rows,
                       const P& p, Distribution& out) {
    const std::uint32_t w = tables.graph().id(p);
    const auto moves = tables.white_moves(w);
    for (std::uint64_t bits = tables.moves(w, learned_choice(q, tables, w, rows)); bits;
         bits &= bits - 1)
        out.add(moves[std::size_t(std::countr_zero(bits))]);
}

}  // namespace

MovePolicy learned_policy(const learn::QTable& q, const KrkTables& tables, QRows rows) {
    return [&q, &tables, rows](const Position& p, MoveDistribution& out) {
        add_learned_moves(q, tables, rows, p, out);
    };
}

SizedMovePolicy learned_policy(const learn::QTable& q, const SizedKrkTables& tables, QRows rows) {
    return [&q, &tables, rows](const sized::Position& p, SizedMoveDistribution& out) {
        add_learned_moves(q, tables, rows, p, out);
    };
}

MovePolicy learned_policy(const learn::QTable& q) {
    return [&q](const Position& p, MoveDistribution& out) {
        const Analysis a = analyse(p);
        const RState s = rstate(p, a);
        const int choice = learned_choice(q, p, a, s);
        for (Move m : raction_table()[std::size_t(choice)].instantiate(p, a)) out.add(m);
    };
}

}  // namespace rookie::krk
