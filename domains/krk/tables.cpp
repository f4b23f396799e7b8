#include "domains/krk/tables.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <thread>

#include "board/movegen.hpp"

namespace rookie::krk {

namespace {

constexpr int AnyMove = RActionCount - 1;

}  // namespace

template <class P>
BasicKrkTables<P>::BasicKrkTables(const Graph& graph, const Tablebase& tb, RSpaceView view)
    : graph_(graph), view_(view) {
    view_.ractions |= learn::ActionMask{1} << AnyMove;
    const std::uint32_t nw = graph.white_count(), nb = graph.black_count();
    rstate_.resize(nw);
    applicable_.resize(nw);
    move_begin_.reserve(std::size_t(nw) + 1);
    entry_begin_.reserve(std::size_t(nw) + 1);
    // The starts in consecutive blocks, one a thread (r-states and offers written in place,
    // the rest into the block's part), the parts then appended in order.
    const unsigned threads =
        std::max(1u, std::min(std::thread::hardware_concurrency(), nw / 4096 + 1));
    std::vector<Part> parts(threads);
    auto run = [&](unsigned t) {
        const auto from = static_cast<std::uint32_t>(std::uint64_t{nw} * t / threads);
        const auto to = static_cast<std::uint32_t>(std::uint64_t{nw} * (t + 1) / threads);
        for (std::uint32_t w = from; w < to; ++w) add_start(w, parts[t]);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (auto& th : pool) th.join();
    // Room for all parts first: growing by doubling would hold old and new arrays at once
    // (6.1 GB at the peak on 16 x 16 for 3.9 GB of tables).
    std::size_t moves = 0, entries = 0;
    for (const Part& part : parts) {
        moves += part.move.size();
        entries += part.entry_action.size();
    }
    move_.reserve(moves);
    target_.reserve(moves);
    entry_action_.reserve(entries);
    entry_bits_.reserve(entries);
    for (Part& part : parts) append(part);
    reply_begin_.reserve(std::size_t(nb) + 1);
    best_begin_.reserve(std::size_t(nb) + 1);
    reply_.reserve(std::size_t(nb) * 8);  // a king has at most 8 steps: address space only
    best_.reserve(std::size_t(nb) * 8);
    for (std::uint32_t b = 0; b < nb; ++b) add_black(tb, b);
}

// Start w's r-state, its offered r-actions and their moves over the legal moves they use.
template <class P>
void BasicKrkTables<P>::add_start(std::uint32_t w, Part& part) {
    const P p = graph_.white_position(w);
    const BasicAnalysis<P> a = analyse(p);
    const RState st = krk::rstate(p, a);
    rstate_[w] = st & view_.relations;
    const auto legal = legal_moves(p);
    // Each offered r-action's moves as bits over the legal moves.
    std::array<std::uint64_t, RActionCount> over_legal{};
    const auto& table = raction_table();
    for (int k = 0; k < RActionCount; ++k) {
        const auto& r = table[std::size_t(k)];
        if (!(view_.ractions >> k & 1) || !krk::applicable(r, st)) continue;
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
            part.move.push_back(legal[j]);
            part.target.push_back(graph_.id(make_move(p, legal[j])));
        }
    part.move_end.push_back(std::uint32_t(part.move.size()));
    for (int k = 0; k < RActionCount; ++k) {
        const std::uint64_t bits = over_legal[std::size_t(k)];
        if (!bits) continue;
        std::uint64_t renumbered = 0;
        for (std::size_t j = 0; j < legal.size(); ++j)
            if (bits >> j & 1) renumbered |= std::uint64_t{1} << rank[j];
        part.entry_action.push_back(std::uint8_t(k));
        part.entry_bits.push_back(renumbered);
    }
    part.entry_end.push_back(std::uint32_t(part.entry_action.size()));
}

// Appends a part's starts after those already stored, its offsets shifted, and frees it (so
// that the peak is the tables and one part, not twice the tables).
template <class P>
void BasicKrkTables<P>::append(Part& part) {
    assert(move_.size() + part.move.size() < 0xFFFFFFFFu);
    const auto moves = std::uint32_t(move_.size()), entries = std::uint32_t(entry_action_.size());
    for (std::uint32_t end : part.move_end) move_begin_.push_back(moves + end);
    for (std::uint32_t end : part.entry_end) entry_begin_.push_back(entries + end);
    move_.insert(move_.end(), part.move.begin(), part.move.end());
    target_.insert(target_.end(), part.target.begin(), part.target.end());
    entry_action_.insert(entry_action_.end(), part.entry_action.begin(), part.entry_action.end());
    entry_bits_.insert(entry_bits_.end(), part.entry_bits.begin(), part.entry_bits.end());
    part = Part{};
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
