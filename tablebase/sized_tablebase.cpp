#include "tablebase/sized_tablebase.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

#include "tablebase/retrograde.hpp"
#include "tablebase/square_set.hpp"

namespace rookie::sized {

SizedTablebase::SizedTablebase(int size, std::vector<std::uint8_t> white,
                               std::vector<std::uint8_t> black)
    : size_(size), white_(std::move(white)), black_(std::move(black)) {
    const auto cells = static_cast<std::size_t>(size * size);
    if (white_.size() != cells * cells * cells || black_.size() != white_.size())
        throw std::invalid_argument("a " + std::to_string(size) + "x" + std::to_string(size) +
                                    " tablebase needs " + std::to_string(cells * cells * cells) +
                                    " values per side");
}

std::uint8_t SizedTablebase::value(const Position& p) const {
    assert(p.size == size_ && p.has_rook());
    return values(p.side_to_move)[placement_index(p)];
}

SizedTablebase build_sized_tablebase(int n, SizedTimings* timings) {
    if (n < MinSize || n > MaxSize)
        throw std::invalid_argument("board size " + std::to_string(n) + " is not " +
                                    std::to_string(MinSize) + ".." + std::to_string(MaxSize));
    const auto cells = static_cast<std::size_t>(n * n);
    std::vector<std::uint8_t> white(cells * cells * cells, IllegalValue), black(white);
    const RetrogradeTimings t = retrograde<SquareSet256>(n, white, black);
    if (timings)
        *timings = {.classify = t.classify,
                    .propagate = t.propagate + t.finish,
                    .rounds = t.iterations,
                    .working_bytes = t.working_bytes};
    return SizedTablebase(n, std::move(white), std::move(black));
}

SizedStats compute_stats(const SizedTablebase& tb, bool classes) {
    SizedStats s;
    const int n = tb.size();
    s.size = n;
    const auto cells = static_cast<std::size_t>(n * n);
    const std::size_t total = cells * cells * cells;
    double sum = 0;
    for (Color side : {Color::White, Color::Black}) {
        const auto& values = tb.values(side);
        auto& histogram = side == Color::White ? s.white_histogram : s.black_histogram;
        const auto k = static_cast<std::size_t>(rookie::index(side));
        for (std::size_t i = 0; i < total; ++i) {
            const std::uint8_t v = values[i];
            if (v == IllegalValue) continue;
            ++s.legal[k];
            if (v == DrawValue) {
                if (side == Color::White) {
                    ++s.white_not_won;
                    continue;
                }
                ++s.draws;
                s.stalemated += count_moves(placement_at(n, i, side)) == 0;
                continue;
            }
            if (histogram.size() <= v) histogram.resize(v + 1u, 0);
            ++histogram[v];
            if (side == Color::White) {
                sum += v;
                s.longest = std::max<int>(s.longest, v);
            } else {
                s.mated += v == 0;
            }
            if (!classes) continue;
            const Position p = placement_at(n, i, side);
            bool representative = true;
            for (Symmetry sym : AllSymmetries)
                if (tb.placement_index(transform(sym, p)) < i) {
                    representative = false;
                    break;
                }
            if (!representative) continue;
            const std::size_t plies = side == Color::White ? 2u * v - 1 : 2u * v;
            if (s.ply_classes.size() <= plies) s.ply_classes.resize(plies + 1, 0);
            ++s.ply_classes[plies];
        }
    }
    s.mean_white_dtm = s.legal[0] ? sum / double(s.legal[0]) : 0;
    return s;
}

}  // namespace rookie::sized
