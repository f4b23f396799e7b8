#include "tablebase/tablebase.hpp"

#include <algorithm>
#include <cassert>
#include <type_traits>

#include "board/movegen.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie {

Tablebase::Tablebase(std::vector<std::uint8_t> values) : values_(std::move(values)) {
    assert(values_.size() == IndexSize);
}

namespace {

// One probe and one choice of best moves for every board: all they read of a table is
// value(position), and legal_moves and make_move are the position's own (found by
// argument-dependent lookup).
template <class Table, class P>
Probe probe_table(const Table& tb, const P& p) {
    if (!p.has_rook()) return {Outcome::Draw, std::nullopt};
    const std::uint8_t v = tb.value(p);
    assert(v != IllegalValue);
    if (v == DrawValue) return {Outcome::Draw, std::nullopt};
    if (v == 0 && p.side_to_move == Color::Black) return {Outcome::Mated, 0};
    return {Outcome::Win, v};
}

template <class Table, class P>
auto best_moves_in(const Table& tb, const P& p) {
    const auto all = legal_moves(p);
    if (!p.has_rook()) return all;
    const std::uint8_t v = tb.value(p);
    std::remove_const_t<decltype(all)> best;
    if (p.side_to_move == Color::White) {
        // A won position has a move to a black loss one shorter; none is shorter.
        for (auto m : all)
            if (tb.value(make_move(p, m)) + 1 == v) best.push_back(m);
        return best;
    }
    // Black: take the rook if it can; otherwise resist as long as possible.
    for (auto m : all)
        if (m.to() == p.white_rook) best.push_back(m);
    if (!best.empty()) return best;
    int longest = -1;
    for (auto m : all) longest = std::max<int>(longest, tb.value(make_move(p, m)));
    for (auto m : all)
        if (tb.value(make_move(p, m)) == longest) best.push_back(m);
    return best;
}

}  // namespace

Probe Tablebase::probe(const Position& p) const {
    return probe_table(*this, p);
}
MoveList Tablebase::best_moves(const Position& p) const {
    return best_moves_in(*this, p);
}
Probe sized::SizedTablebase::probe(const sized::Position& p) const {
    return probe_table(*this, p);
}
sized::MoveList sized::SizedTablebase::best_moves(const sized::Position& p) const {
    return best_moves_in(*this, p);
}

std::string describe(const Probe& probe) {
    if (probe.outcome == Outcome::Mated) return "checkmated";
    if (probe.outcome == Outcome::Draw) return "draw";
    return "mate in " + std::to_string(*probe.dtm);
}

std::uint32_t canonical_index(const Position& p) {
    std::uint32_t best = position_index(p);
    for (Symmetry sym : AllSymmetries) best = std::min(best, position_index(transform(sym, p)));
    return best;
}

TablebaseStats compute_stats(const Tablebase& tb) {
    TablebaseStats s;
    double dtm_sum = 0;
    for (std::uint32_t i = 0; i < IndexSize; ++i) {
        const std::uint8_t v = tb.value(i);
        if (v == IllegalValue) continue;
        const Position p = position_from_index(i);
        const auto side = static_cast<std::size_t>(index(p.side_to_move));
        const bool representative = canonical_index(p) == i;
        ++s.legal[side];
        s.unique[side] += representative;
        if (v == DrawValue) {
            if (side == 0) {
                ++s.white_losses_or_draws;
                continue;
            }
            ++s.draws;
            s.draw_classes += representative;
            s.stalemated += count_moves(p) == 0;
            continue;
        }
        ++s.histogram[side][v];
        s.longest[side] = std::max<int>(s.longest[side], v);
        if (side == 0) dtm_sum += v;
        if (side == 1) {
            s.mated += v == 0;
            s.black_class_histogram[v] += representative;
        }
    }
    s.mean_white_dtm = s.legal[0] ? dtm_sum / double(s.legal[0]) : 0;
    return s;
}

}  // namespace rookie
