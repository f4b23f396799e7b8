#include "board/movegen.hpp"

namespace rookie {

MoveList legal_moves(const Position& p) {
    MoveList list;
    if (p.side_to_move == Color::White) {
        for (Square to : squares(white_king_targets(p))) list.push_back(Move(p.white_king, to));
        for (Square to : squares(rook_targets(p))) list.push_back(Move(p.white_rook, to));
    } else {
        for (Square to : squares(black_king_targets(p))) list.push_back(Move(p.black_king, to));
    }
    return list;
}

}  // namespace rookie
