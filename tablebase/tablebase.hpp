#pragma once
// The KRK tablebase: the game-theoretic value of every KRK position, both sides to move.
//
// Values are depths to mate in *white moves* (docs/reference.md): with white to move, n means
// white mates on its n-th move; with black to move, n means white still needs n moves after
// black's reply, and 0 means black is checkmated now. Draws are the black-to-move positions
// where black is stalemated or can take the rook; every legal white-to-move position is won.
//
// The table is indexed by board/index.hpp's dense index ((stm*64 + wk)*64 + wr)*64 + bk, one
// byte per slot (512 KiB). The 8 board symmetries are not folded into the index: the solver
// works on all (wk, wr) pairs at once with bitboards of black-king squares, and the whole table
// fits in the L2 cache. Symmetry is used to check the table (every value is invariant under
// the 8 transforms) and to count the 28,056 classes that equal the UCI krkopt data set.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "board/index.hpp"
#include "board/move.hpp"
#include "board/position.hpp"

namespace rookie {

/// A slot's byte: 0..MaxDtm a depth to mate, or one of these.
inline constexpr std::uint8_t DrawValue = 0xFE;
inline constexpr std::uint8_t IllegalValue = 0xFF;
inline constexpr int MaxDtm = 16;

enum class Outcome : std::uint8_t { Win, Draw, Mated };

struct Probe {
    Outcome outcome = Outcome::Draw;
    std::optional<int> dtm;  // white moves to mate; 0 when black is mated; none for draws
};

class Tablebase {
  public:
    Tablebase() = default;
    /// Takes one byte per index slot (IndexSize of them).
    explicit Tablebase(std::vector<std::uint8_t> values);

    /// The raw value of a slot: a DTM, DrawValue or IllegalValue.
    [[nodiscard]] std::uint8_t value(std::uint32_t index) const { return values_[index]; }
    /// The raw value of a position with its rook.
    [[nodiscard]] std::uint8_t value(const Position& p) const { return values_[position_index(p)]; }
    [[nodiscard]] std::span<const std::uint8_t> values() const { return values_; }
    [[nodiscard]] bool empty() const { return values_.empty(); }
    /// The board's n, as sized::SizedTablebase has it.
    [[nodiscard]] static constexpr int size() { return 8; }

    /// The value of a legal position (K vs K is a draw).
    [[nodiscard]] Probe probe(const Position& p) const;

    /// White to move: the moves that keep the DTM optimal (mate soonest). Black to move: the
    /// longest resistance: take the rook when possible, else the replies that maximise the DTM.
    /// K vs K: every legal move. Empty when the side to move has no move. (tablebase.cpp:
    /// probe and best_moves are written once for this table and sized::SizedTablebase.)
    [[nodiscard]] MoveList best_moves(const Position& p) const;

    bool operator==(const Tablebase&) const = default;

  private:
    std::vector<std::uint8_t> values_;
};

/// "mate in n", "draw" or "checkmated", as rookie prints a probe.
[[nodiscard]] std::string describe(const Probe& probe);

/// Counts over the whole table, as docs/reference.md lists them.
struct TablebaseStats {
    std::array<long, 2> legal{};   // [white to move, black to move]
    std::array<long, 2> unique{};  // symmetry classes of legal positions
    long mated = 0;                // black to move, checkmated
    long stalemated = 0;           // black to move, stalemated
    long draws = 0;                // black to move, draw (stalemate or rook lost)
    long draw_classes = 0;         // symmetry classes of those draws
    std::array<int, 2> longest{};  // largest DTM per side
    double mean_white_dtm = 0;     // mean over legal white-to-move positions
    std::array<std::array<long, MaxDtm + 1>, 2> histogram{};  // [side][dtm] placements
    std::array<long, MaxDtm + 1> black_class_histogram{};     // the krkopt class distribution
    long white_losses_or_draws = 0;  // white to move and not won: 0 in a correct table
};

[[nodiscard]] TablebaseStats compute_stats(const Tablebase& tb);

/// The symmetry class representative of a position: the smallest index of its 8 images.
[[nodiscard]] std::uint32_t canonical_index(const Position& p);

}  // namespace rookie
