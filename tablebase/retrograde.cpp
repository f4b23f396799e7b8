#include "tablebase/retrograde.hpp"

#include <chrono>

#include "board/attacks.hpp"

namespace rookie {

// The solver works on all black-king squares at once. For each placement of the white pieces
// (a "pair" wk, wr; 64 x 64 of them, those with wk == wr unused) it keeps bitboards whose bit
// bk says something about the position (wk, wr, bk):
//
//   legal_w / legal_b   the position is legal with white / black to move
//   control             squares the black king may not step to: next to the white king or on
//                       the rook's lines, seen through the black king (so stepping back along
//                       a checking rook's line stays illegal). An undefended rook's own square
//                       is not in it: the black king may take the rook.
//   draw_b              black to move and drawn: stalemated, or the rook can be taken
//   won_w / lost_b      white to move wins / black to move loses within the current depth
//
// Phases:
//   1. classify:   legality, control, mates (lost_b at depth 0), stalemates and captures.
//   2. propagate:  for n = 1, 2, ...:
//        white wins in n  = legal_w and some white move reaches a black loss in n-1;
//        black loses in n = legal_b, not drawn, and every king step lands in control or on a
//                           white win in <= n (a mate, having no step at all, is in from n=0);
//      until a round adds nothing. Each new bit records its n.
//   3. finish:     legal positions that no round reached are draws (black escapes mate
//                  forever). KRK has none with white to move and the tests check that; the
//                  depths themselves were written as one byte per index while propagating.
//
// A white move from (wk, wr) is either a king step to wk' (the bits of lost_b[wk'][wr]) or a
// rook slide to s along a ray (lost_b[wk][s], minus the bk squares the rook passed over, where
// the black king would have blocked it). A black step in direction d from bk is tested for all
// bk at once by shifting the target set back by d.

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t pair_of(Square wk, Square wr) {
    return static_cast<std::size_t>(index(wk) * 64 + index(wr));
}

struct Step {
    int delta;        // square index difference of the king step
    Bitboard origin;  // squares from which the step stays on the board
};

constexpr std::array<Step, 8> KingSteps = [] {
    std::array<Step, 8> steps{};
    std::size_t i = 0;
    for (int dr = -1; dr <= 1; ++dr)
        for (int df = -1; df <= 1; ++df) {
            if (df == 0 && dr == 0) continue;
            Bitboard origin = ~Empty;
            if (df > 0) origin &= ~FileH;
            if (df < 0) origin &= ~FileA;
            if (dr > 0) origin &= ~Rank8;
            if (dr < 0) origin &= ~Rank1;
            steps[i++] = Step{8 * dr + df, origin};
        }
    return steps;
}();

// Black-king squares from which every king step lands in `good` (or would leave the board).
constexpr Bitboard every_step_into(Bitboard good) {
    Bitboard all = ~Empty;
    for (const Step& s : KingSteps) {
        const Bitboard back = s.delta > 0 ? good >> s.delta : good << -s.delta;
        all &= (back & s.origin) | ~s.origin;
    }
    return all;
}

struct Solver {
    std::array<Bitboard, 4096> legal_w{}, legal_b{}, control{}, draw_b{}, won_w{}, lost_b{};
    std::vector<std::uint8_t> values = std::vector<std::uint8_t>(IndexSize, IllegalValue);

    void record(Color side, Square wk, Square wr, Bitboard bks, std::uint8_t v) {
        Position p;
        p.white_king = wk;
        p.white_rook = wr;
        p.side_to_move = side;
        for (Square bk : squares(bks)) {
            p.black_king = bk;
            values[position_index(p)] = v;
        }
    }

    void classify() {
        for (Square wk : AllSquares)
            for (Square wr : AllSquares) {
                if (wk == wr) continue;
                const std::size_t i = pair_of(wk, wr);
                const Bitboard rook_lines = rook_attacks(wr, bb(wk));
                const Bitboard rook_defended = king_attacks(wk) & bb(wr);
                control[i] = king_attacks(wk) | rook_lines;
                legal_b[i] = ~(king_attacks(wk) | bb(wk) | bb(wr));
                legal_w[i] = legal_b[i] & ~rook_lines;
                const Bitboard no_move = legal_b[i] & every_step_into(control[i]);
                const Bitboard mated = no_move & rook_lines;
                const Bitboard stalemated = no_move & ~rook_lines;
                const Bitboard can_take = rook_defended ? Empty : legal_b[i] & king_attacks(wr);
                draw_b[i] = stalemated | can_take;
                lost_b[i] = mated;
                record(Color::Black, wk, wr, mated, 0);
                record(Color::Black, wk, wr, draw_b[i], DrawValue);
            }
    }

    void finish() {
        for (Square wk : AllSquares)
            for (Square wr : AllSquares) {
                if (wk == wr) continue;
                const std::size_t i = pair_of(wk, wr);
                record(Color::White, wk, wr, legal_w[i] & ~won_w[i], DrawValue);
                record(Color::Black, wk, wr, legal_b[i] & ~lost_b[i] & ~draw_b[i], DrawValue);
            }
    }

    // White wins in n: some move reaches a black loss in <= n-1 (lost_b holds exactly those).
    bool propagate_white(std::uint8_t n) {
        bool changed = false;
        for (Square wk : AllSquares)
            for (Square wr : AllSquares) {
                if (wk == wr) continue;
                const std::size_t i = pair_of(wk, wr);
                Bitboard reach = Empty;
                for (Square to : squares(king_attacks(wk) & ~bb(wr)))
                    reach |= lost_b[pair_of(to, wr)];
                for (std::size_t d = 0; d < 4; ++d) {
                    Bitboard passed = Empty;
                    const Bitboard ray = detail::Rays[d][static_cast<std::size_t>(index(wr))];
                    // Walk the ray outward from the rook, nearest square first.
                    Bitboard rest = ray;
                    while (rest) {
                        const Square s = d < 2 ? lowest(rest) : highest(rest);
                        rest &= ~bb(s);
                        if (s == wk) break;
                        reach |= lost_b[pair_of(wk, s)] & ~passed;
                        passed |= bb(s);
                    }
                }
                const Bitboard fresh = reach & legal_w[i] & ~won_w[i];
                if (fresh) {
                    won_w[i] |= fresh;
                    record(Color::White, wk, wr, fresh, n);
                    changed = true;
                }
            }
        return changed;
    }

    // Black loses in n: not drawn, and every step lands in control or on a white win in <= n.
    bool propagate_black(std::uint8_t n) {
        bool changed = false;
        for (Square wk : AllSquares)
            for (Square wr : AllSquares) {
                if (wk == wr) continue;
                const std::size_t i = pair_of(wk, wr);
                const Bitboard fresh =
                    legal_b[i] & ~draw_b[i] & ~lost_b[i] & every_step_into(control[i] | won_w[i]);
                if (fresh) {
                    lost_b[i] |= fresh;
                    record(Color::Black, wk, wr, fresh, n);
                    changed = true;
                }
            }
        return changed;
    }
};

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

Tablebase build_tablebase(RetrogradeTimings* timings) {
    RetrogradeTimings t;
    Solver solver;

    auto start = Clock::now();
    solver.classify();
    t.classify = seconds_since(start);

    start = Clock::now();
    for (std::uint8_t n = 1;; ++n) {
        ++t.iterations;
        const bool white = solver.propagate_white(n);
        const bool black = solver.propagate_black(n);
        if (!white && !black) break;
    }
    t.propagate = seconds_since(start);

    start = Clock::now();
    solver.finish();
    Tablebase tb(std::move(solver.values));
    t.finish = seconds_since(start);
    if (timings) *timings = t;
    return tb;
}

}  // namespace rookie
