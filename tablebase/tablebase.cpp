#include "tablebase/tablebase.hpp"

#include <algorithm>
#include <cassert>

#include "board/movegen.hpp"

namespace rookie {

Tablebase::Tablebase(std::vector<std::uint8_t> values) : values_(std::move(values)) {
    assert(values_.size() == IndexSize);
}

Probe Tablebase::probe(const Position& p) const {
    if (!p.has_rook()) return {Outcome::Draw, std::nullopt};
    const std::uint8_t v = values_[position_index(p)];
    assert(v != IllegalValue);
    if (v == DrawValue) return {Outcome::Draw, std::nullopt};
    if (v == 0 && p.side_to_move == Color::Black) return {Outcome::Mated, 0};
    return {Outcome::Win, v};
}

MoveList Tablebase::best_moves(const Position& p) const {
    const MoveList all = legal_moves(p);
    if (!p.has_rook()) return all;
    const std::uint8_t v = values_[position_index(p)];
    MoveList best;
    if (p.side_to_move == Color::White) {
        // A won position has a move to a black loss one shorter; none is shorter.
        for (Move m : all)
            if (values_[position_index(make_move(p, m))] + 1 == v) best.push_back(m);
        return best;
    }
    // Black: take the rook if it can; otherwise resist as long as possible.
    for (Move m : all)
        if (m.to() == p.white_rook) best.push_back(m);
    if (!best.empty()) return best;
    int longest = -1;
    for (Move m : all) longest = std::max<int>(longest, values_[position_index(make_move(p, m))]);
    for (Move m : all)
        if (values_[position_index(make_move(p, m))] == longest) best.push_back(m);
    return best;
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
