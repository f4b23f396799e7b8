#include <algorithm>

#include "board/sized_notation.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie::sized {

namespace {

void error(VerifyReport& r, std::size_t keep, const std::string& what) {
    ++r.errors;
    if (r.first.size() < keep) r.first.push_back(what);
}

}  // namespace

VerifyReport check_consistency(const SizedTablebase& tb, std::size_t keep) {
    VerifyReport r;
    const int n = tb.size();
    const auto cells = static_cast<std::size_t>(n * n);
    for (Color side : {Color::White, Color::Black})
        for (std::size_t i = 0; i < cells * cells * cells; ++i) {
            const Position p = placement_at(n, i, side);
            const std::uint8_t v = tb.values(side)[i];
            if (!is_legal(p)) {
                if (v != IllegalValue)
                    error(r, keep, "illegal placement has a value: index " + std::to_string(i));
                continue;
            }
            ++r.checked;
            if (v == IllegalValue) {
                error(r, keep, to_fen(p) + ": legal position marked illegal");
                continue;
            }
            for (Symmetry sym : AllSymmetries)
                if (tb.value(transform(sym, p)) != v)
                    error(r, keep,
                          to_fen(p) + ": value differs from its image under symmetry " +
                              std::to_string(static_cast<int>(sym)));
            const MoveList moves = legal_moves(p);
            if (side == Color::White) {
                if (v == DrawValue || v == 0) {
                    error(r, keep, to_fen(p) + ": white to move is not won");
                    continue;
                }
                int best = 1000;
                for (Move m : moves) {
                    const std::uint8_t after = tb.value(make_move(p, m));
                    if (after != DrawValue) best = std::min<int>(best, after);
                }
                if (best + 1 != v)
                    error(r, keep,
                          to_fen(p) + ": mate in " + std::to_string(v) +
                              " but the best move reaches " +
                              (best == 1000 ? std::string("no loss")
                                            : "a loss in " + std::to_string(best)));
                continue;
            }
            if (moves.empty()) {
                if (v != (in_check(p) ? 0 : DrawValue))
                    error(r, keep, to_fen(p) + ": mate/stalemate value is wrong");
                continue;
            }
            if (std::any_of(moves.begin(), moves.end(),
                            [&](Move m) { return m.to() == p.white_rook; })) {
                if (v != DrawValue)
                    error(r, keep, to_fen(p) + ": black can take the rook but it is not a draw");
                continue;
            }
            int worst = -1;
            for (Move m : moves) worst = std::max<int>(worst, tb.value(make_move(p, m)));
            if (v != worst)
                error(r, keep,
                      to_fen(p) + ": value " + std::to_string(v) + " but the longest reply gives " +
                          std::to_string(worst));
        }
    return r;
}

}  // namespace rookie::sized
