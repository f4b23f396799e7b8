#include "board/sized.hpp"

#include <algorithm>
#include <cstdlib>

#include "board/position.hpp"

namespace rookie::sized {

namespace {

constexpr std::array<std::array<int, 2>, 8> KingSteps = {
    {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};

bool on(const Position& p, Square s) {
    return s != Square::None && on_board(p.size, file_of(s), rank_of(s));
}

// The squares next to `from` on p's board, in square order, that are not `own` and not next to
// `other` (the other king), while visit(square) returns true; false when it stopped early.
template <class Visit>
bool king_steps(const Position& p, Square from, Square own, Square other, Visit visit) {
    const int x = file_of(from), y = rank_of(from);
    for (const auto& [dx, dy] : KingSteps) {
        if (!on_board(p.size, x + dx, y + dy)) continue;
        const Square t = make_square(x + dx, y + dy);
        if (t == own || distance(t, other) <= 1) continue;
        if (!visit(t)) return false;
    }
    return true;
}

// Squares the black king may step to: on the board, not next to the white king, not attacked
// by the rook (seen through the black king); the rook's square when it is undefended. As
// king_steps, while visit returns true.
template <class Visit>
bool black_targets(const Position& p, Visit visit) {
    return king_steps(p, p.black_king, Square::None, p.white_king, [&](Square t) {
        return (p.has_rook() && t != p.white_rook && rook_attacks_through(p, t)) || visit(t);
    });
}

template <class Visit>
void white_king_targets(const Position& p, Visit visit) {
    king_steps(p, p.white_king, p.white_rook, p.black_king, [&](Square t) {
        visit(t);
        return true;
    });
}

// In square order: the file below the rook, its rank left to right, the file above.
template <class Visit>
void rook_targets(const Position& p, Visit visit) {
    if (!p.has_rook()) return;
    const int x = file_of(p.white_rook), y = rank_of(p.white_rook);
    auto free = [&](int tx, int ty) {
        const Square t = make_square(tx, ty);
        return t != p.white_king && t != p.black_king;
    };
    int down = y, left = x, right = x, up = y;  // the farthest squares reached on each ray
    while (down > 0 && free(x, down - 1)) --down;
    while (left > 0 && free(left - 1, y)) --left;
    while (right + 1 < p.size && free(right + 1, y)) ++right;
    while (up + 1 < p.size && free(x, up + 1)) ++up;
    for (int ty = down; ty < y; ++ty) visit(make_square(x, ty));
    for (int tx = left; tx <= right; ++tx)
        if (tx != x) visit(make_square(tx, y));
    for (int ty = y + 1; ty <= up; ++ty) visit(make_square(x, ty));
}

}  // namespace

std::string to_string(Square s) {
    if (s == Square::None) return "-";
    return std::string(1, static_cast<char>('a' + file_of(s))) + std::to_string(rank_of(s) + 1);
}

std::optional<Square> parse_square(std::string_view text, int size) {
    if (text.size() < 2 || text.size() > 3) return std::nullopt;
    const int file = text[0] - 'a';
    if (file < 0 || file >= size) return std::nullopt;
    if (text[1] < '1' || text[1] > '9') return std::nullopt;  // no leading zero
    int rank = text[1] - '0';
    if (text.size() == 3) {
        if (text[2] < '0' || text[2] > '9') return std::nullopt;
        rank = 10 * rank + (text[2] - '0');
    }
    if (rank > size) return std::nullopt;
    return make_square(file, rank - 1);
}

std::optional<std::string_view> legality_error(const Position& p) {
    if (p.size < MinSize || p.size > MaxSize) return "board size out of range";
    if (!on(p, p.white_king)) return "white king missing";
    if (!on(p, p.black_king)) return "black king missing";
    if (p.has_rook() && !on(p, p.white_rook)) return "rook off the board";
    return placement_error(p);
}

MoveList legal_moves(const Position& p) {
    MoveList out;
    if (p.side_to_move == Color::White) {
        // KingSteps and rook_targets run in square order.
        white_king_targets(p, [&](Square t) { out.push_back(Move(p.white_king, t)); });
        rook_targets(p, [&](Square t) { out.push_back(Move(p.white_rook, t)); });
    } else {
        black_targets(p, [&](Square t) {
            out.push_back(Move(p.black_king, t));
            return true;
        });
    }
    return out;
}

int count_moves(const Position& p) {
    int n = 0;
    if (p.side_to_move == Color::White) {
        white_king_targets(p, [&](Square) { ++n; });
        rook_targets(p, [&](Square) { ++n; });
    } else {
        black_targets(p, [&](Square) { return ++n > 0; });
    }
    return n;
}

bool has_legal_move(const Position& p) {
    if (p.side_to_move == Color::White) return count_moves(p) > 0;
    return !black_targets(p, [](Square) { return false; });
}

std::uint64_t perft(const Position& p, int depth) {
    if (depth <= 0) return 1;
    if (depth == 1) return static_cast<std::uint64_t>(count_moves(p));
    std::uint64_t nodes = 0;
    for (Move m : legal_moves(p)) nodes += perft(make_move(p, m), depth - 1);
    return nodes;
}

Position random_position(std::mt19937_64& rng, int size, Color side_to_move) {
    std::uniform_int_distribution<int> coordinate(0, size - 1);
    for (;;) {
        Position p;
        p.size = static_cast<std::uint8_t>(size);
        p.white_king = make_square(coordinate(rng), coordinate(rng));
        p.white_rook = make_square(coordinate(rng), coordinate(rng));
        p.black_king = make_square(coordinate(rng), coordinate(rng));
        p.side_to_move = side_to_move;
        if (is_legal(p)) return p;
    }
}

Position from_8x8(const rookie::Position& p) {
    return Position{8,
                    from_8x8(p.white_king),
                    from_8x8(p.white_rook),
                    from_8x8(p.black_king),
                    p.side_to_move,
                    p.halfmove_clock,
                    p.fullmove_number};
}

rookie::Position to_8x8(const Position& p) {
    assert(p.size == 8);
    rookie::Position q;
    q.white_king = to_8x8(p.white_king);
    q.white_rook = to_8x8(p.white_rook);
    q.black_king = to_8x8(p.black_king);
    q.side_to_move = p.side_to_move;
    q.halfmove_clock = p.halfmove_clock;
    q.fullmove_number = p.fullmove_number;
    return q;
}

}  // namespace rookie::sized
