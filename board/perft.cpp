#include "board/perft.hpp"

#include "board/movegen.hpp"

namespace rookie {

namespace {

// The recursion walks target bitboards directly, without a MoveList, and counts the last ply
// with a popcount. White's and black's plies alternate, so the side is a template parameter.
template <Color Side>
std::uint64_t count(const Position& p, int depth) {
    if (depth == 1) return static_cast<std::uint64_t>(count_moves(p));
    std::uint64_t nodes = 0;
    if constexpr (Side == Color::White) {
        Position q = p;
        q.side_to_move = Color::Black;
        for (Square to : squares(white_king_targets(p))) {
            q.white_king = to;
            nodes += count<Color::Black>(q, depth - 1);
        }
        q.white_king = p.white_king;
        for (Square to : squares(rook_targets(p))) {
            q.white_rook = to;
            nodes += count<Color::Black>(q, depth - 1);
        }
    } else {
        Position q = p;
        q.side_to_move = Color::White;
        for (Square to : squares(black_king_targets(p))) {
            q.black_king = to;
            q.white_rook = to == p.white_rook ? Square::None : p.white_rook;
            nodes += count<Color::White>(q, depth - 1);
        }
    }
    return nodes;
}

}  // namespace

std::uint64_t perft(const Position& p, int depth) {
    if (depth <= 0) return 1;
    return p.side_to_move == Color::White ? count<Color::White>(p, depth)
                                          : count<Color::Black>(p, depth);
}

std::vector<std::pair<Move, std::uint64_t>> perft_divide(const Position& p, int depth) {
    std::vector<std::pair<Move, std::uint64_t>> out;
    for (Move m : legal_moves(p)) out.emplace_back(m, perft(make_move(p, m), depth - 1));
    return out;
}

}  // namespace rookie
