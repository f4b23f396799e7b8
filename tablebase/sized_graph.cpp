#include "tablebase/sized_graph.hpp"

#include <algorithm>

namespace rookie::sized {

SizedGraph::SizedGraph(const SizedTablebase& tb) : tb_(&tb) {
    // Each side's legal positions by increasing value (draws last), index order within: the
    // order PositionGraph numbers them in, so that Gauss-Seidel sweeps run from the mates out.
    const std::size_t total = tb.values(Color::White).size();
    for (Color side : {Color::White, Color::Black}) {
        const auto& values = tb.values(side);
        auto& order = side == Color::White ? white_ : black_;
        auto& ids = side == Color::White ? white_id_ : black_id_;
        std::array<std::vector<std::uint32_t>, 256> by_value;
        for (std::size_t i = 0; i < total; ++i)
            if (values[i] != IllegalValue) by_value[values[i]].push_back(std::uint32_t(i));
        for (auto& bucket : by_value) {
            order.insert(order.end(), bucket.begin(), bucket.end());
            std::vector<std::uint32_t>().swap(bucket);
        }
        ids.assign(total, NoId);
        for (std::uint32_t k = 0; k < order.size(); ++k) ids[order[k]] = k;
    }
    reserve_black(black_.size());
    for (std::uint32_t b = 0; b < black_.size(); ++b)
        add_black(black_position(b), [this](const Position& q) { return id(q); });
}

std::uint32_t SizedGraph::target(std::uint32_t w, Move m) const {
    const Position p = white_position(w);
    if (!legal_moves(p).contains(m)) return NoId;
    return id(make_move(p, m));
}

}  // namespace rookie::sized
