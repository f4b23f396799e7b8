#include "board/position.hpp"

#include "board/attacks.hpp"

namespace rookie {

bool black_in_check(const Position& p) {
    return p.has_rook() && contains(rook_attacks(p.white_rook, bb(p.white_king)), p.black_king);
}

bool in_check(const Position& p) {
    // White can only be attacked by the black king, which legality keeps at a distance.
    return p.side_to_move == Color::Black ? black_in_check(p)
                                          : contains(king_attacks(p.black_king), p.white_king);
}

std::optional<std::string_view> legality_error(const Position& p) {
    return placement_error(p);
}

Position transform(Symmetry sym, const Position& p) {
    Position q = p;
    q.white_king = transform(sym, p.white_king);
    q.white_rook = transform(sym, p.white_rook);
    q.black_king = transform(sym, p.black_king);
    return q;
}

}  // namespace rookie
