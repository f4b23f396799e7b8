#include "tests/naive_movegen.hpp"

#include <algorithm>
#include <cstdlib>

namespace rookie::testing {

namespace {

struct Xy {
    int x = -1;
    int y = -1;
    bool present() const { return x >= 0; }
    bool operator==(const Xy&) const = default;
};

Xy xy(Square s) {
    if (s == Square::None) return {};
    const int i = static_cast<int>(s);
    return {i % 8, i / 8};
}

struct Board {
    Xy wk, wr, bk;
};

Board board_of(const Position& p) {
    return {xy(p.white_king), xy(p.white_rook), xy(p.black_king)};
}

bool occupied(const Board& b, int x, int y) {
    const Xy s{x, y};
    return b.wk == s || b.wr == s || b.bk == s;
}

bool king_step(Xy a, int x, int y) {
    return std::max(std::abs(a.x - x), std::abs(a.y - y)) == 1;
}

// A rook on `r` reaches (x, y): same line, every square strictly between empty.
bool rook_reaches(const Board& b, Xy r, int x, int y) {
    if (!r.present() || (r.x != x && r.y != y) || (r.x == x && r.y == y)) return false;
    const int dx = (x > r.x) - (x < r.x);
    const int dy = (y > r.y) - (y < r.y);
    for (int cx = r.x + dx, cy = r.y + dy; cx != x || cy != y; cx += dx, cy += dy)
        if (occupied(b, cx, cy)) return false;
    return true;
}

bool attacked(const Board& b, int x, int y, Color by) {
    if (by == Color::White) return king_step(b.wk, x, y) || rook_reaches(b, b.wr, x, y);
    return king_step(b.bk, x, y);
}

}  // namespace

bool naive_attacked(const Position& p, int target_file, int target_rank, Color by) {
    return attacked(board_of(p), target_file, target_rank, by);
}

bool naive_in_check(const Position& p) {
    const Board b = board_of(p);
    return p.side_to_move == Color::White ? attacked(b, b.wk.x, b.wk.y, Color::Black)
                                          : attacked(b, b.bk.x, b.bk.y, Color::White);
}

std::vector<Move> naive_moves(const Position& p) {
    const Board b = board_of(p);
    std::vector<Move> moves;
    auto consider = [&](Xy from, bool is_rook, int x, int y) {
        Board after = b;
        if (p.side_to_move == Color::White) {
            // White may not land on its own piece nor capture the black king.
            if (occupied(b, x, y)) return;
            if (is_rook ? !rook_reaches(b, from, x, y) : !king_step(from, x, y)) return;
            (is_rook ? after.wr : after.wk) = Xy{x, y};
            if (attacked(after, after.wk.x, after.wk.y, Color::Black)) return;
        } else {
            if (!king_step(from, x, y)) return;
            if (b.wk == Xy{x, y}) return;
            if (b.wr == Xy{x, y}) after.wr = {};  // the capture
            after.bk = Xy{x, y};
            if (attacked(after, x, y, Color::White)) return;
        }
        moves.emplace_back(make_square(from.x, from.y), make_square(x, y));
    };
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            if (p.side_to_move == Color::White) {
                consider(b.wk, false, x, y);
                if (b.wr.present()) consider(b.wr, true, x, y);
            } else {
                consider(b.bk, false, x, y);
            }
        }
    std::sort(moves.begin(), moves.end());
    return moves;
}

}  // namespace rookie::testing
