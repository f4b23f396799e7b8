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
    if (p.white_king == Square::None) return "white king missing";
    if (p.black_king == Square::None) return "black king missing";
    if (p.white_king == p.black_king || p.white_rook == p.white_king ||
        p.white_rook == p.black_king)
        return "two pieces on one square";
    if (distance(p.white_king, p.black_king) <= 1) return "kings are adjacent";
    if (p.side_to_move == Color::White && black_in_check(p)) return "side not to move is in check";
    return std::nullopt;
}

Position transform(Symmetry sym, const Position& p) {
    Position q = p;
    q.white_king = transform(sym, p.white_king);
    q.white_rook = transform(sym, p.white_rook);
    q.black_king = transform(sym, p.black_king);
    return q;
}

}  // namespace rookie
