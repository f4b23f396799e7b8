#include "tablebase/graph.hpp"

#include <algorithm>

#include "board/movegen.hpp"

namespace rookie {

PositionGraph::PositionGraph(const Tablebase& tb) : id_(IndexSize, NoId) {
    // Number each side's legal positions by increasing value (draws last), index order within.
    std::vector<std::uint32_t> order[2];
    for (std::uint32_t i = 0; i < IndexSize; ++i)
        if (tb.value(i) != IllegalValue) order[i >> 18].push_back(i);
    for (auto& side : order)
        std::stable_sort(side.begin(), side.end(), [&](std::uint32_t a, std::uint32_t b) {
            return tb.value(a) < tb.value(b);
        });
    for (std::uint32_t k = 0; k < order[0].size(); ++k) {
        id_[order[0][k]] = k;
        white_.push_back(position_from_index(order[0][k]));
    }
    for (std::uint32_t k = 0; k < order[1].size(); ++k) {
        id_[order[1][k]] = k;
        black_.push_back(position_from_index(order[1][k]));
    }

    white_begin_.reserve(white_.size() + 1);
    white_begin_.push_back(0);
    for (const Position& p : white_) {
        for (Move m : legal_moves(p)) {
            white_move_.push_back(m);
            white_to_.push_back(id(make_move(p, m)));
        }
        white_begin_.push_back(static_cast<std::uint32_t>(white_to_.size()));
    }

    black_begin_.reserve(black_.size() + 1);
    black_begin_.push_back(0);
    for (const Position& p : black_) {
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

}  // namespace rookie
