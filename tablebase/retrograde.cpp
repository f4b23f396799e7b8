#include "tablebase/retrograde.hpp"

#include <cassert>
#include <chrono>
#include <vector>

#include "tablebase/square_set.hpp"

namespace rookie {

// The solver works on all black-king squares at once. For each placement of the white pieces
// (a "pair" wk, wr; n^2 x n^2 of them, those with wk == wr unused) it keeps square sets
// (square_set.hpp: a Bitboard on 8x8, 256 bits on n x n) whose bit bk says something about the
// position (wk, wr, bk):
//
//   legal_w    the position is legal with white to move
//   losable    legal with black to move and not stalemated: in check, or with a king step
//   safe       squares the black king may step to: on the board, not next to the white king,
//              not on the rook's lines seen through the black king (so stepping back along a
//              checking rook's line stays illegal). An undefended rook's own square is safe:
//              the black king takes it, a draw that no round ever turns into a loss.
//   won        white to move wins within the current depth
//   lost       black to move loses within the current depth
//
// Phases:
//   1. classify:   the sets above; the mates (in check, no safe step) are lost in 0.
//   2. propagate:  for d = 0, 1, ...:
//        white wins in d+1  = legal_w, not yet won, and some white move reaches lost:
//                             a king step to wk' (lost[wk'][wr]) or a rook slide to s along a
//                             ray (lost[wk][s], minus the bk squares the rook passed over,
//                             where the black king would have blocked it);
//        black loses in d+1 = losable, not yet lost, and no safe step leads out of won:
//                             bk is not in escape(safe & ~won);
//      until a round adds no win. A black king step keeps wk and wr, so only the pairs that
//      gained a win are looked at for losses.
//   3. finish:     legal positions that no round reached are draws (stalemates, rook
//                  captures, and black escaping mate forever, which KRK has on no board the
//                  tests check); the depths were written as one byte each while propagating.
//
// escape(X), the squares with a king step into X, is the union of X shifted back by each of
// the 8 steps (index difference dx + Stride * dy), the file wrap masked off: all the black
// king's steps of a placement in 8 shifts of one set.

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// The n x n board as the solver sees it: squares by dense index (n * rank + file, 0..n^2-1),
// bits by the set's index (Stride * rank + file).
template <class Set>
class Geometry {
  public:
    static constexpr int S = Stride<Set>;

    struct Cell {
        Set bit;   // the square
        Set near;  // the king's neighbours on the board
        // The king's steps, step[0 .. steps), and the rook's 4 rays, ray[ray_end[d] ..
        // ray_end[d + 1]) nearest square first, as dense indices.
        std::uint8_t steps = 0;
        std::array<std::uint8_t, 8> step{};
        std::array<std::uint8_t, 5> ray_end{};
        std::array<std::uint8_t, std::size_t{2} * (S - 1)> ray{};
    };

    explicit Geometry(int size) : n(size), cells(static_cast<std::size_t>(size * size)) {
        assert(size >= 1 && size <= S);
        for (int i = 0; i < S * S; ++i) {
            if (i % S != 0) not_first_file |= square_set<Set>(i);
            if (i % S != S - 1) not_last_file |= square_set<Set>(i);
        }
        squares.resize(cells);
        for (int r = 0; r < n; ++r)
            for (int f = 0; f < n; ++f) {
                dense[static_cast<std::size_t>(S * r + f)] = static_cast<std::uint8_t>(n * r + f);
                board |= square_set<Set>(S * r + f);
                describe(squares[static_cast<std::size_t>(n * r + f)], f, r);
            }
    }

    // Squares with a king step into x.
    [[nodiscard]] Set escape(const Set& x) const {
        Set out{};
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy) continue;
                const Set to = dx > 0 ? x & not_first_file : dx < 0 ? x & not_last_file : x;
                const int delta = dx + S * dy;  // the step; its origin is to - delta
                out |= delta > 0 ? to >> delta : to << -delta;
            }
        return out & board;
    }

    // The rook's lines from wr, blocked by the white king (seen through the black king).
    [[nodiscard]] Set rook_through(std::size_t wk, std::size_t wr) const {
        const Cell& r = squares[wr];
        Set out{};
        for (std::size_t d = 0; d < 4; ++d)
            for (std::size_t j = r.ray_end[d]; j < r.ray_end[d + 1] && r.ray[j] != wk; ++j)
                out |= squares[r.ray[j]].bit;
        return out;
    }

    int n;
    std::size_t cells;
    Set board{}, not_first_file{}, not_last_file{};
    std::array<std::uint8_t, std::size_t{S} * S> dense{};  // [set index] the dense index
    std::vector<Cell> squares;                             // [dense index]

  private:
    [[nodiscard]] bool inside(int file, int rank) const {
        return file >= 0 && file < n && rank >= 0 && rank < n;
    }

    void describe(Cell& sq, int f, int r) const {
        sq.bit = square_set<Set>(S * r + f);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if ((dx || dy) && inside(f + dx, r + dy)) {
                    sq.near |= square_set<Set>(S * (r + dy) + f + dx);
                    sq.step[sq.steps++] = static_cast<std::uint8_t>(n * (r + dy) + f + dx);
                }
        std::size_t j = 0;
        constexpr std::array<std::array<int, 2>, 4> Directions = {
            {{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
        for (std::size_t d = 0; d < 4; ++d) {
            const auto [dx, dy] = Directions[d];
            for (int x = f + dx, y = r + dy; inside(x, y); x += dx, y += dy)
                sq.ray[j++] = static_cast<std::uint8_t>(n * y + x);
            sq.ray_end[d + 1] = static_cast<std::uint8_t>(j);
        }
    }
};

template <class Set>
class Solver {
  public:
    Solver(int size, std::span<std::uint8_t> white, std::span<std::uint8_t> black)
        : g_(size),
          pairs_(g_.cells * g_.cells),
          legal_w_(pairs_),
          losable_(pairs_),
          safe_(pairs_),
          won_(pairs_),
          lost_(pairs_),
          gained_(pairs_),
          values_{white, black} {
        assert(white.size() == pairs_ * g_.cells && black.size() == white.size());
    }

    [[nodiscard]] std::size_t working_bytes() const {
        return 5 * pairs_ * sizeof(Set) + pairs_ + 2 * pairs_ * g_.cells;
    }

    void classify() {
        for (std::size_t wk = 0; wk < g_.cells; ++wk)
            for (std::size_t wr = 0; wr < g_.cells; ++wr) {
                if (wk == wr) continue;
                const std::size_t p = wk * g_.cells + wr;
                const Set through = g_.rook_through(wk, wr);
                const Set legal_b = legal_black(wk, wr);
                safe_[p] = g_.board & ~(g_.squares[wk].near | g_.squares[wk].bit | through);
                const Set can_move = g_.escape(safe_[p]);
                const Set check = legal_b & through;
                legal_w_[p] = legal_b & ~through;
                losable_[p] = legal_b & (check | can_move);
                lost_[p] = check & ~can_move;  // mated
                record(Color::Black, p, lost_[p], 0);
            }
    }

    // White wins in d + 1: some move reaches a black loss in <= d (lost holds exactly those).
    // Returns whether any pair gained a win.
    bool propagate_white(std::uint8_t d) {
        bool any_gain = false;
        for (std::size_t wk = 0; wk < g_.cells; ++wk)
            for (std::size_t wr = 0; wr < g_.cells; ++wr) {
                const std::size_t p = wk * g_.cells + wr;
                gained_[p] = false;
                if (wk == wr) continue;
                const Set open = legal_w_[p] & ~won_[p];
                if (!any(open)) continue;
                const Set fresh = open & reach(wk, wr);
                if (!any(fresh)) continue;
                won_[p] |= fresh;
                record(Color::White, p, fresh, d + 1);
                gained_[p] = any_gain = true;
            }
        return any_gain;
    }

    // Black loses in d + 1: no safe step leads out of a white win in <= d + 1.
    void propagate_black(std::uint8_t d) {
        for (std::size_t p = 0; p < pairs_; ++p) {
            if (!gained_[p]) continue;
            const Set fresh = losable_[p] & ~lost_[p] & ~g_.escape(safe_[p] & ~won_[p]);
            lost_[p] |= fresh;
            record(Color::Black, p, fresh, d + 1);
        }
    }

    void finish() {
        for (std::size_t wk = 0; wk < g_.cells; ++wk)
            for (std::size_t wr = 0; wr < g_.cells; ++wr) {
                if (wk == wr) continue;
                const std::size_t p = wk * g_.cells + wr;
                record(Color::White, p, legal_w_[p] & ~won_[p], DrawValue);
                record(Color::Black, p, legal_black(wk, wr) & ~lost_[p], DrawValue);
            }
    }

  private:
    // Black-king squares of a legal position: on the board, off and not next to the white king,
    // off the rook.
    [[nodiscard]] Set legal_black(std::size_t wk, std::size_t wr) const {
        return g_.board & ~(g_.squares[wk].near | g_.squares[wk].bit | g_.squares[wr].bit);
    }

    // The black-king squares from which some white move of (wk, wr) reaches a black loss.
    [[nodiscard]] Set reach(std::size_t wk, std::size_t wr) const {
        const std::size_t n2 = g_.cells;
        const auto& k = g_.squares[wk];
        Set out{};
        for (std::size_t j = 0; j < k.steps; ++j)
            if (k.step[j] != wr) out |= lost_[k.step[j] * n2 + wr];
        const auto& r = g_.squares[wr];
        for (std::size_t d = 0; d < 4; ++d) {
            Set passed{};
            for (std::size_t j = r.ray_end[d]; j < r.ray_end[d + 1]; ++j) {
                const std::size_t s = r.ray[j];
                if (s == wk) break;
                out |= lost_[wk * n2 + s] & ~passed;
                passed |= g_.squares[s].bit;
            }
        }
        return out;
    }

    void record(Color side, std::size_t pair, const Set& s, std::uint8_t v) {
        std::uint8_t* out = values_[static_cast<std::size_t>(index(side))].data() + pair * g_.cells;
        for_each_index(s, [&](int i) { out[g_.dense[static_cast<std::size_t>(i)]] = v; });
    }

    Geometry<Set> g_;
    std::size_t pairs_;
    std::vector<Set> legal_w_, losable_, safe_, won_, lost_;
    std::vector<char> gained_;  // [pair] whether the last white round added a win
    std::array<std::span<std::uint8_t>, 2> values_;
};

}  // namespace

template <class Set>
RetrogradeTimings retrograde(int size, std::span<std::uint8_t> white,
                             std::span<std::uint8_t> black) {
    RetrogradeTimings t;
    Solver<Set> solver(size, white, black);
    t.working_bytes = solver.working_bytes();

    auto start = Clock::now();
    solver.classify();
    t.classify = seconds_since(start);

    start = Clock::now();
    for (std::uint8_t d = 0;; ++d) {
        ++t.iterations;
        if (!solver.propagate_white(d)) break;
        solver.propagate_black(d);
    }
    t.propagate = seconds_since(start);

    start = Clock::now();
    solver.finish();
    t.finish = seconds_since(start);
    return t;
}

template RetrogradeTimings retrograde<Bitboard>(int, std::span<std::uint8_t>,
                                                std::span<std::uint8_t>);
template RetrogradeTimings retrograde<SquareSet256>(int, std::span<std::uint8_t>,
                                                    std::span<std::uint8_t>);

Tablebase build_tablebase(RetrogradeTimings* timings) {
    std::vector<std::uint8_t> values(IndexSize, IllegalValue);
    const std::span<std::uint8_t> all(values);
    const std::size_t half = IndexSize / 2;  // white to move, then black (board/index.hpp)
    const RetrogradeTimings t = retrograde<Bitboard>(8, all.first(half), all.last(half));
    if (timings) *timings = t;
    return Tablebase(std::move(values));
}

}  // namespace rookie
