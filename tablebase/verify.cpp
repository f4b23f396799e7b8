#include "tablebase/verify.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "board/fen.hpp"
#include "board/movegen.hpp"

namespace rookie {

namespace {

void error(VerifyReport& r, std::size_t keep, const std::string& what) {
    ++r.errors;
    if (r.first.size() < keep) r.first.push_back(what);
}

}  // namespace

VerifyReport check_consistency(const Tablebase& tb, std::size_t keep) {
    VerifyReport r;
    for (std::uint32_t i = 0; i < IndexSize; ++i) {
        const Position p = position_from_index(i);
        const std::uint8_t v = tb.value(i);
        if (!is_legal(p)) {
            if (v != IllegalValue)
                error(r, keep, "illegal placement has a value: index " + std::to_string(i));
            continue;
        }
        ++r.checked;
        const std::string fen = to_fen(p);
        if (v == IllegalValue) {
            error(r, keep, fen + ": legal position marked illegal");
            continue;
        }
        for (Symmetry sym : AllSymmetries)
            if (tb.value(position_index(transform(sym, p))) != v)
                error(r, keep,
                      fen + ": value differs from its image under symmetry " +
                          std::to_string(static_cast<int>(sym)));
        const MoveList moves = legal_moves(p);
        if (p.side_to_move == Color::White) {
            if (v == DrawValue || v == 0) {
                error(r, keep, fen + ": white to move is not won");
                continue;
            }
            int best = 1000;
            for (Move m : moves) {
                const std::uint8_t after = tb.value(position_index(make_move(p, m)));
                if (after != DrawValue) best = std::min<int>(best, after);
            }
            if (best + 1 != v)
                error(r, keep,
                      fen + ": mate in " + std::to_string(v) + " but the best move reaches " +
                          (best == 1000 ? std::string("no loss")
                                        : "a loss in " + std::to_string(best)));
            continue;
        }
        const bool can_take =
            std::any_of(moves.begin(), moves.end(), [&](Move m) { return m.to() == p.white_rook; });
        if (moves.empty()) {
            const std::uint8_t expected = in_check(p) ? 0 : DrawValue;
            if (v != expected) error(r, keep, fen + ": mate/stalemate value is wrong");
            continue;
        }
        if (can_take) {
            if (v != DrawValue)
                error(r, keep, fen + ": black can take the rook but it is not a draw");
            continue;
        }
        int worst = -1;
        for (Move m : moves)
            worst = std::max<int>(worst, tb.value(position_index(make_move(p, m))));
        if (v != worst)
            error(r, keep,
                  fen + ": value " + std::to_string(v) + " but the longest reply gives " +
                      std::to_string(worst));
    }
    return r;
}

VerifyReport check_krkopt(const Tablebase& tb, std::istream& rows, std::size_t keep) {
    static const std::array<const char*, 17> names = {
        "zero", "one", "two",    "three",  "four",     "five",     "six",     "seven",  "eight",
        "nine", "ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen"};
    VerifyReport r;
    std::string line;
    for (long n = 1; std::getline(rows, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string part; std::getline(ss, part, ',');) f.push_back(part);
        const std::string where = "row " + std::to_string(n) + " '" + line + "'";
        auto square = [&](std::size_t k) { return parse_square(f[k] + f[k + 1]); };
        if (f.size() != 7 || !square(0) || !square(2) || !square(4)) {
            error(r, keep, where + ": not a krkopt row");
            continue;
        }
        Position p;
        p.white_king = *square(0);
        p.white_rook = *square(2);
        p.black_king = *square(4);
        p.side_to_move = Color::Black;
        ++r.checked;
        if (!is_legal(p)) {
            error(r, keep, where + ": illegal position");
            continue;
        }
        const std::uint8_t v = tb.value(position_index(p));
        const std::string ours = v == DrawValue ? "draw" : names[v];
        if (ours != f[6]) error(r, keep, where + ": rookie says " + ours);
    }
    return r;
}

}  // namespace rookie
