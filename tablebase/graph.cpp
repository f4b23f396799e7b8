#include "tablebase/graph.hpp"

#include <array>

#include "board/movegen.hpp"

namespace rookie {

PositionGraph::PositionGraph(const Tablebase& tb) : id_(IndexSize, NoId) {
    // Number each side's legal positions by increasing value (draws last), index order within:
    // a counting sort on the one-byte values.
    for (std::uint32_t side = 0; side < 2; ++side) {
        const std::uint32_t from = side << 18, to = (side + 1) << 18;
        std::array<std::uint32_t, 257> start{};
        for (std::uint32_t i = from; i < to; ++i)
            if (tb.value(i) != IllegalValue) ++start[tb.value(i) + 1u];
        for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
        auto& positions = side == 0 ? white_ : black_;
        positions.resize(start.back());
        for (std::uint32_t i = from; i < to; ++i) {
            if (tb.value(i) == IllegalValue) continue;
            const std::uint32_t k = start[tb.value(i)]++;
            id_[i] = k;
            positions[k] = position_from_index(i);
        }
    }

    // Room for every move up front (MoveList's capacity each: address space, not memory, for
    // what stays unused), so that the arrays are never copied while they grow.
    white_move_.reserve(white_.size() * MoveList::Capacity);
    white_to_.reserve(white_.size() * MoveList::Capacity);
    reserve_black(black_.size());
    white_begin_.reserve(white_.size() + 1);
    white_begin_.push_back(0);
    for (const Position& p : white_) {
        for (Move m : legal_moves(p)) {
            white_move_.push_back(m);
            white_to_.push_back(id(make_move(p, m)));
        }
        white_begin_.push_back(static_cast<std::uint32_t>(white_to_.size()));
    }

    for (const Position& p : black_) add_black(p, [this](const Position& q) { return id(q); });
}

}  // namespace rookie
