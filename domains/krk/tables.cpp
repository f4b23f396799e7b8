#include "domains/krk/tables.hpp"

#include <array>
#include <cassert>

#include "board/movegen.hpp"

namespace rookie::krk {

namespace {

constexpr int AnyMove = RActionCount - 1;

}  // namespace

template <class P>
BasicKrkTables<P>::BasicKrkTables(const Graph& graph, const Tablebase& tb) : graph_(graph) {
    const std::uint32_t nw = graph.white_count(), nb = graph.black_count();
    rstate_.resize(nw);
    applicable_.resize(nw);
    move_begin_.reserve(std::size_t(nw) + 1);
    entry_begin_.reserve(std::size_t(nw) + 1);
    for (std::uint32_t w = 0; w < nw; ++w) add_start(w);
    reply_begin_.reserve(std::size_t(nb) + 1);
    best_begin_.reserve(std::size_t(nb) + 1);
    for (std::uint32_t b = 0; b < nb; ++b) add_black(tb, b);
}

// Start w's r-state, its offered r-actions and their moves over the legal moves they use.
template <class P>
void BasicKrkTables<P>::add_start(std::uint32_t w) {
    const P p = graph_.white_position(w);
    const BasicAnalysis<P> a = analyse(p);
    const RState st = krk::rstate(p, a);
    rstate_[w] = st;
    const auto legal = legal_moves(p);
    // Each offered r-action's moves as bits over the legal moves.
    std::array<std::uint64_t, RActionCount> over_legal{};
    const auto& table = raction_table();
    for (int k = 0; k < RActionCount; ++k) {
        const auto& r = table[std::size_t(k)];
        if (!krk::applicable(r, st)) continue;
        const auto own = r.moves_of(p, a);
        for (std::size_t j = 0; j < legal.size(); ++j)
            if (own.contains(legal[j])) over_legal[std::size_t(k)] |= std::uint64_t{1} << j;
        if (over_legal[std::size_t(k)]) applicable_[w] |= learn::ActionMask{1} << k;
    }
    const learn::ActionMask any = learn::ActionMask{1} << AnyMove;
    if (applicable_[w] & ~any) over_legal[AnyMove] = 0;  // never played greedily here
    std::uint64_t used = 0;
    for (std::uint64_t bits : over_legal) used |= bits;
    // Renumber: bit j of the legal moves becomes bit (its rank among the used ones), so the
    // k-th move of an r-action is the same move in either numbering.
    std::array<int, 64> rank{};
    int n = 0;
    for (std::size_t j = 0; j < legal.size(); ++j)
        if (used >> j & 1) {
            rank[j] = n++;
            move_.push_back(legal[j]);
            target_.push_back(graph_.id(make_move(p, legal[j])));
        }
    move_begin_.push_back(std::uint32_t(move_.size()));
    for (int k = 0; k < RActionCount; ++k) {
        const std::uint64_t bits = over_legal[std::size_t(k)];
        if (!bits) continue;
        std::uint64_t renumbered = 0;
        for (std::size_t j = 0; j < legal.size(); ++j)
            if (bits >> j & 1) renumbered |= std::uint64_t{1} << rank[j];
        entry_action_.push_back(std::uint8_t(k));
        entry_bits_.push_back(renumbered);
    }
    entry_begin_.push_back(std::uint32_t(entry_action_.size()));
    assert(move_.size() < 0xFFFFFFFFu);
}

// Black position b's replies: every legal move (random defender) and the tablebase's
// longest-resistance ones (optimal defender), NoId for the capture of the rook.
template <class P>
void BasicKrkTables<P>::add_black(const Tablebase& tb, std::uint32_t b) {
    const P p = graph_.black_position(b);
    auto id_after = [&](Move m) {
        return m.to() == p.white_rook ? NoId : graph_.id(make_move(p, m));
    };
    for (Move m : legal_moves(p)) reply_.push_back(id_after(m));
    for (Move m : tb.best_moves(p)) best_.push_back(id_after(m));
    reply_begin_.push_back(std::uint32_t(reply_.size()));
    best_begin_.push_back(std::uint32_t(best_.size()));
}

template class BasicKrkTables<Position>;
template class BasicKrkTables<sized::Position>;

}  // namespace rookie::krk
