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
    // A king has at most 8 steps: reserving them costs address space, not memory, and spares
    // the copies of a growing array (black_to_ is 400 MB on 16 x 16).
    black_to_.reserve(black_.size() * 8);
    black_begin_.reserve(black_.size() + 1);
    black_begin_.push_back(0);
    black_moves_.reserve(black_.size());
    black_flags_.reserve(black_.size());
    for (std::uint32_t b = 0; b < black_.size(); ++b) {
        const Position p = black_position(b);
        const MoveList moves = legal_moves(p);
        std::uint8_t flags = 0;
        for (Move m : moves) {
            if (m.to() == p.white_rook)
                flags |= CanTake;
            else
                black_to_.push_back(id(make_move(p, m)));
        }
        if (moves.empty()) flags |= in_check(p) ? Mated : Stalemated;
        black_moves_.push_back(static_cast<std::uint8_t>(moves.size()));
        black_flags_.push_back(flags);
        black_begin_.push_back(static_cast<std::uint32_t>(black_to_.size()));
    }
}

Position SizedGraph::white_position(std::uint32_t w) const {
    return placement_at(tb_->size(), white_[w], Color::White);
}

Position SizedGraph::black_position(std::uint32_t b) const {
    return placement_at(tb_->size(), black_[b], Color::Black);
}

std::uint32_t SizedGraph::id(const Position& p) const {
    const std::size_t i = tb_->placement_index(p);
    return p.side_to_move == Color::White ? white_id_[i] : black_id_[i];
}

std::uint32_t SizedGraph::target(std::uint32_t w, Move m) const {
    const Position p = white_position(w);
    if (!legal_moves(p).contains(m)) return NoId;
    return id(make_move(p, m));
}

}  // namespace rookie::sized
