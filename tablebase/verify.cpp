#include "tablebase/verify.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/sized_notation.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie {

namespace {

void error(VerifyReport& r, std::size_t keep, const std::string& what) {
    ++r.errors;
    if (r.first.size() < keep) r.first.push_back(what);
}

// Every slot of a table, legal or not: f(its position, its stored value, its index).
template <class F>
void for_each_slot(const Tablebase& tb, F&& f) {
    for (std::uint32_t i = 0; i < IndexSize; ++i) f(position_from_index(i), tb.value(i), i);
}
template <class F>
void for_each_slot(const sized::SizedTablebase& tb, F&& f) {
    const auto cells = static_cast<std::size_t>(tb.size() * tb.size());
    for (Color side : {Color::White, Color::Black})
        for (std::size_t i = 0; i < cells * cells * cells; ++i)
            f(sized::placement_at(tb.size(), i, side), tb.values(side)[i], i);
}

// White to move, mate in v: some move reaches a black loss in v - 1, none a shorter one.
template <class Table, class P>
void check_white(const Table& tb, const P& p, std::uint8_t v, VerifyReport& r, std::size_t keep) {
    if (v == DrawValue || v == 0) return error(r, keep, to_fen(p) + ": white to move is not won");
    int best = 1000;
    for (auto m : legal_moves(p)) {
        const std::uint8_t after = tb.value(make_move(p, m));
        if (after != DrawValue) best = std::min<int>(best, after);
    }
    if (best + 1 != v)
        error(r, keep,
              to_fen(p) + ": mate in " + std::to_string(v) + " but the best move reaches " +
                  (best == 1000 ? std::string("no loss") : "a loss in " + std::to_string(best)));
}

// Black to move: mated (0) or stalemated (a draw) with no move, a draw when it can take the
// rook, else lost in the largest value over its replies.
template <class Table, class P>
void check_black(const Table& tb, const P& p, std::uint8_t v, VerifyReport& r, std::size_t keep) {
    const auto moves = legal_moves(p);
    if (moves.empty()) {
        if (v != (in_check(p) ? 0 : DrawValue))
            error(r, keep, to_fen(p) + ": mate/stalemate value is wrong");
        return;
    }
    if (std::any_of(moves.begin(), moves.end(), [&](auto m) { return m.to() == p.white_rook; })) {
        if (v != DrawValue)
            error(r, keep, to_fen(p) + ": black can take the rook but it is not a draw");
        return;
    }
    int worst = -1;
    for (auto m : moves) worst = std::max<int>(worst, tb.value(make_move(p, m)));
    if (v != worst)
        error(r, keep,
              to_fen(p) + ": value " + std::to_string(v) + " but the longest reply gives " +
                  std::to_string(worst));
}

// The Bellman conditions, the symmetries and the illegal slots of any board's table.
template <class Table>
VerifyReport check_table(const Table& tb, std::size_t keep) {
    VerifyReport r;
    for_each_slot(tb, [&](const auto& p, std::uint8_t v, std::size_t i) {
        if (!is_legal(p)) {
            if (v != IllegalValue)
                error(r, keep, "illegal placement has a value: index " + std::to_string(i));
            return;
        }
        ++r.checked;
        if (v == IllegalValue) return error(r, keep, to_fen(p) + ": legal position marked illegal");
        for (Symmetry sym : AllSymmetries)
            if (tb.value(transform(sym, p)) != v)
                error(r, keep,
                      to_fen(p) + ": value differs from its image under symmetry " +
                          std::to_string(static_cast<int>(sym)));
        if (p.side_to_move == Color::White)
            check_white(tb, p, v, r, keep);
        else
            check_black(tb, p, v, r, keep);
    });
    return r;
}

}  // namespace

VerifyReport check_consistency(const Tablebase& tb, std::size_t keep) {
    return check_table(tb, keep);
}

VerifyReport sized::check_consistency(const SizedTablebase& tb, std::size_t keep) {
    return check_table(tb, keep);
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
