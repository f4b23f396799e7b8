#pragma once
// The KRK tablebase of an n x n board, 3 <= n <= 16, built by retrograde analysis.
//
// Values are those of the 8x8 tablebase (tablebase.hpp): depths to mate in white moves, with
// DrawValue and IllegalValue. The table keeps one byte per placement and side to move, in the
// dense index
//     ((wk * n^2 + wr) * n^2 + bk),   square = n * rank + file,
// one array per side to move: 2 n^6 bytes (2 x 16,777,216 on 16 x 16). The 8x8 table keeps its
// own index and SQLite rows; a sized table is stored as these two arrays, one blob each
// (store/sized_tablebase_table.hpp).
//
// The solver is the 8x8 one (retrograde.hpp: one algorithm over the square-set type) with
// 256-bit sets in place of bitboards: for each placement of the white pieces, the black king's
// squares as one set, the black king's steps as shifts of the whole set, each white move as one
// OR of the position it leads to. Probe and best moves (tablebase.cpp) and the consistency
// check (verify.cpp) are also the 8x8 table's, written once for both.

#include <array>
#include <cstdint>
#include <vector>

#include "board/sized.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie::sized {

class SizedTablebase {
  public:
    SizedTablebase() = default;
    /// Takes the two arrays of a size (n^6 bytes each): white to move, black to move.
    SizedTablebase(int size, std::vector<std::uint8_t> white, std::vector<std::uint8_t> black);

    [[nodiscard]] int size() const { return size_; }
    [[nodiscard]] bool empty() const { return white_.empty(); }
    [[nodiscard]] const std::vector<std::uint8_t>& values(Color side) const {
        return side == Color::White ? white_ : black_;
    }
    /// The dense index of a placement (side to move aside): (wk * n^2 + wr) * n^2 + bk, each
    /// square as rank * n + file. Inline, in 32 bits (n^6 < 2^24): the graph and the exact
    /// evaluator compute it some 10^8 times on 16 x 16.
    [[nodiscard]] std::size_t placement_index(const Position& p) const {
        const auto n = static_cast<std::uint32_t>(size_);
        auto dense = [n](Square s) {
            return static_cast<std::uint32_t>(rank_of(s)) * n +
                   static_cast<std::uint32_t>(file_of(s));
        };
        return (dense(p.white_king) * n * n + dense(p.white_rook)) * n * n + dense(p.black_king);
    }
    [[nodiscard]] std::uint8_t value(const Position& p) const;

    /// As Tablebase::probe and Tablebase::best_moves.
    [[nodiscard]] Probe probe(const Position& p) const;
    [[nodiscard]] MoveList best_moves(const Position& p) const;

    bool operator==(const SizedTablebase&) const = default;

  private:
    int size_ = 0;
    std::vector<std::uint8_t> white_, black_;
};

/// The position of a dense index on an n x n board (inline, in 32 bits, as placement_index).
[[nodiscard]] inline Position placement_at(int size, std::size_t index, Color side) {
    const auto n = static_cast<std::uint32_t>(size);
    const auto cells = n * n;
    auto square = [n](std::uint32_t dense) {
        return make_square(static_cast<int>(dense % n), static_cast<int>(dense / n));
    };
    const auto i = static_cast<std::uint32_t>(index);
    Position p;
    p.size = static_cast<std::uint8_t>(size);
    p.black_king = square(i % cells);
    p.white_rook = square(i / cells % cells);
    p.white_king = square(i / cells / cells);
    p.side_to_move = side;
    return p;
}

/// As RetrogradeTimings, propagate including the finish (the draws marked after the rounds).
struct SizedTimings {
    double classify = 0, propagate = 0;
    int rounds = 0;
    std::size_t working_bytes = 0;  // the solver's sets and the two value arrays
};

/// Solves KRK on n x n (MinSize <= n <= MaxSize).
[[nodiscard]] SizedTablebase build_sized_tablebase(int size, SizedTimings* timings = nullptr);

/// The counts REFERENCE.md and OEIS give for each size.
struct SizedStats {
    int size = 0;
    std::array<long, 2> legal{};  // [white to move, black to move]
    long mated = 0, stalemated = 0, draws = 0;
    long white_not_won = 0;  // 0 in a correct table
    int longest = 0;         // the longest mate, white to move, in white moves (A225552)
    double mean_white_dtm = 0;
    std::vector<long> white_histogram;  // [dtm] placements, white to move
    std::vector<long> black_histogram;  // [dtm] placements, black to move
    /// Positions of both sides up to the 8 symmetries, by distance to mate in plies (A358339):
    /// white to move DTM d is 2d - 1 plies, black to move d is 2d. Filled when asked for.
    std::vector<long> ply_classes;
};

[[nodiscard]] SizedStats compute_stats(const SizedTablebase& tb, bool classes = true);

}  // namespace rookie::sized

#include "tablebase/verify.hpp"

namespace rookie::sized {

/// The Bellman conditions of check_consistency (verify.hpp) at every legal position of the
/// table's size, with the 8 symmetries and the illegal slots.
[[nodiscard]] VerifyReport check_consistency(const SizedTablebase& tb, std::size_t keep = 10);

}  // namespace rookie::sized
