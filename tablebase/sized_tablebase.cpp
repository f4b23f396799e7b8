#include "tablebase/sized_tablebase.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <chrono>
#include <stdexcept>
#include <string>

namespace rookie::sized {

// The solver keeps, for each placement of the white pieces (a "pair" wk, wr, n^4 of them),
// 256-bit sets of black-king squares in the board's 16-stride indexing:
//
//   legal_w    the position is legal with white to move
//   losable    legal with black to move and not stalemated
//   safe       squares the black king may step to: on the board, not next to the white king,
//              not on the rook's lines seen through the black king; an undefended rook's
//              square is safe (the black king takes it, a draw)
//   won        white to move wins within the current depth
//   fresh      black to move loses in exactly the current depth
//
// Phases, as in retrograde.cpp for 8x8:
//   1. classify: the sets above; the mates (no safe step, in check) lose in 0.
//   2. propagate, for d = 0, 1, ...:
//        white wins in d+1 = legal_w, not yet won, and some white move reaches fresh:
//                            a king step to wk' (fresh[wk'][wr]) or a rook slide to s
//                            (fresh[wk][s] minus the squares the rook passed over);
//        black loses in d+1 = losable, not yet lost, and no safe step leads out of won:
//                            escape(safe & ~won) is empty at bk;
//      until a round adds no win. Legal positions never reached stay draws.
// escape(X) is the set of squares with a king step into X: the union of X shifted back by each
// of the 8 steps, the file wrap masked off.

namespace {

using Clock = std::chrono::steady_clock;

struct Set {
    std::array<std::uint64_t, 4> w{};

    Set& operator|=(const Set& o) {
        for (std::size_t i = 0; i < 4; ++i) w[i] |= o.w[i];
        return *this;
    }
    friend Set operator|(Set a, const Set& b) { return a |= b; }
    friend Set operator&(Set a, const Set& b) {
        for (std::size_t i = 0; i < 4; ++i) a.w[i] &= b.w[i];
        return a;
    }
    friend Set operator~(Set a) {
        for (auto& x : a.w) x = ~x;
        return a;
    }
    [[nodiscard]] bool any() const { return (w[0] | w[1] | w[2] | w[3]) != 0; }
    void set(int i) { w[static_cast<std::size_t>(i >> 6)] |= std::uint64_t{1} << (i & 63); }
    [[nodiscard]] bool test(int i) const {
        return (w[static_cast<std::size_t>(i >> 6)] >> (i & 63)) & 1;
    }
    // Bits move to higher indices by k (0 < k < 64), or to lower ones.
    [[nodiscard]] Set up(int k) const {
        Set r;
        for (std::size_t i = 4; i-- > 0;) r.w[i] = w[i] << k | (i ? w[i - 1] >> (64 - k) : 0);
        return r;
    }
    [[nodiscard]] Set down(int k) const {
        Set r;
        for (std::size_t i = 0; i < 4; ++i) r.w[i] = w[i] >> k | (i < 3 ? w[i + 1] << (64 - k) : 0);
        return r;
    }
    template <class F>
    void for_each(F f) const {
        for (std::size_t i = 0; i < 4; ++i)
            for (std::uint64_t x = w[i]; x; x &= x - 1)
                f(static_cast<int>(i * 64) + std::countr_zero(x));
    }
};

Set bit(Square s) {
    Set r;
    r.set(index(s));
    return r;
}

struct Geometry {
    int n;
    Set board, not_file0, not_file15;
    std::vector<Set> king;  // [stride index] the king's neighbours on the board

    explicit Geometry(int size) : n(size), king(256) {
        for (int r = 0; r < n; ++r)
            for (int f = 0; f < n; ++f) board.set(index(make_square(f, r)));
        for (int i = 0; i < 256; ++i) {
            if ((i & 15) != 0) not_file0.set(i);
            if ((i & 15) != 15) not_file15.set(i);
        }
        for (int r = 0; r < n; ++r)
            for (int f = 0; f < n; ++f)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        if ((dx || dy) && on_board(n, f + dx, r + dy))
                            king[static_cast<std::size_t>(index(make_square(f, r)))].set(
                                index(make_square(f + dx, r + dy)));
    }

    // Squares with a king step into x.
    [[nodiscard]] Set escape(const Set& x) const {
        Set out;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy) continue;
                const Set from = dx > 0 ? x & not_file0 : dx < 0 ? x & not_file15 : x;
                const int delta = dx + Stride * dy;  // the step; the origin is target - delta
                out |= delta > 0 ? from.down(delta) : from.up(-delta);
            }
        return out & board;
    }

    // The rook's lines from wr, blocked by the white king (seen through the black king).
    [[nodiscard]] Set rook_through(Square wk, Square wr) const {
        Set out;
        const int x = file_of(wr), y = rank_of(wr);
        for (const auto& [dx, dy] : {std::array{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
            for (int tx = x + dx, ty = y + dy; on_board(n, tx, ty); tx += dx, ty += dy) {
                const Square t = make_square(tx, ty);
                if (t == wk) break;
                out.set(index(t));
            }
        return out;
    }
};

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

SizedTablebase::SizedTablebase(int size, std::vector<std::uint8_t> white,
                               std::vector<std::uint8_t> black)
    : size_(size), white_(std::move(white)), black_(std::move(black)) {
    const auto cells = static_cast<std::size_t>(size * size);
    if (white_.size() != cells * cells * cells || black_.size() != white_.size())
        throw std::invalid_argument("a " + std::to_string(size) + "x" + std::to_string(size) +
                                    " tablebase needs " + std::to_string(cells * cells * cells) +
                                    " values per side");
}

std::size_t SizedTablebase::placement_index(const Position& p) const {
    const auto n = static_cast<std::size_t>(size_);
    auto dense = [&](Square s) {
        return static_cast<std::size_t>(rank_of(s)) * n + static_cast<std::size_t>(file_of(s));
    };
    return (dense(p.white_king) * n * n + dense(p.white_rook)) * n * n + dense(p.black_king);
}

std::uint8_t SizedTablebase::value(const Position& p) const {
    assert(p.size == size_ && p.has_rook());
    return values(p.side_to_move)[placement_index(p)];
}

Probe SizedTablebase::probe(const Position& p) const {
    if (!p.has_rook()) return {Outcome::Draw, std::nullopt};
    const std::uint8_t v = value(p);
    assert(v != IllegalValue);
    if (v == DrawValue) return {Outcome::Draw, std::nullopt};
    if (v == 0 && p.side_to_move == Color::Black) return {Outcome::Mated, 0};
    return {Outcome::Win, v};
}

MoveList SizedTablebase::best_moves(const Position& p) const {
    const MoveList all = legal_moves(p);
    if (!p.has_rook()) return all;
    const std::uint8_t v = value(p);
    MoveList best;
    if (p.side_to_move == Color::White) {
        for (Move m : all)
            if (value(make_move(p, m)) + 1 == v) best.push_back(m);
        return best;
    }
    for (Move m : all)
        if (m.to() == p.white_rook) best.push_back(m);
    if (!best.empty()) return best;
    int longest = -1;
    for (Move m : all) longest = std::max<int>(longest, value(make_move(p, m)));
    for (Move m : all)
        if (value(make_move(p, m)) == longest) best.push_back(m);
    return best;
}

Position placement_at(int size, std::size_t index, Color side) {
    const auto cells = static_cast<std::size_t>(size * size);
    auto square = [&](std::size_t dense) {
        return make_square(static_cast<int>(dense) % size, static_cast<int>(dense) / size);
    };
    Position p;
    p.size = static_cast<std::uint8_t>(size);
    p.black_king = square(index % cells);
    p.white_rook = square(index / cells % cells);
    p.white_king = square(index / cells / cells);
    p.side_to_move = side;
    return p;
}

SizedTablebase build_sized_tablebase(int n, SizedTimings* timings) {
    if (n < MinSize || n > MaxSize)
        throw std::invalid_argument("board size " + std::to_string(n) + " is not " +
                                    std::to_string(MinSize) + ".." + std::to_string(MaxSize));
    const auto start = Clock::now();
    const Geometry g(n);
    const auto cells = static_cast<std::size_t>(n * n);
    const std::size_t pairs = cells * cells;
    auto square = [&](std::size_t dense) {
        return make_square(static_cast<int>(dense) % n, static_cast<int>(dense) / n);
    };
    auto dense = [&](int i) { return static_cast<std::size_t>((i >> 4) * n + (i & 15)); };
    auto pair_of = [&](Square wk, Square wr) {
        return dense(index(wk)) * cells + dense(index(wr));
    };

    std::vector<Set> legal_w(pairs), losable(pairs), safe(pairs), won(pairs), fresh(pairs),
        lost(pairs);
    std::vector<std::uint8_t> white(pairs * cells, IllegalValue),
        black(pairs * cells, IllegalValue);
    std::vector<char> changed(pairs, 0);

    auto record = [&](std::vector<std::uint8_t>& values, std::size_t pair, const Set& s, int v) {
        s.for_each([&](int i) { values[pair * cells + dense(i)] = static_cast<std::uint8_t>(v); });
    };

    // 1. classify
    for (std::size_t wkd = 0; wkd < cells; ++wkd)
        for (std::size_t wrd = 0; wrd < cells; ++wrd) {
            if (wkd == wrd) continue;
            const Square wk = square(wkd), wr = square(wrd);
            const std::size_t p = wkd * cells + wrd;
            const Set& near = g.king[static_cast<std::size_t>(index(wk))];
            const Set through = g.rook_through(wk, wr);
            const Set legal_b = g.board & ~near & ~bit(wk) & ~bit(wr);
            legal_w[p] = legal_b & ~through;
            safe[p] = g.board & ~near & ~through & ~bit(wk);
            const Set can_move = g.escape(safe[p]);
            const Set check = legal_b & through;
            losable[p] = legal_b & (check | can_move);
            fresh[p] = check & ~can_move;  // mated
            lost[p] = fresh[p];
            record(white, p, legal_w[p], DrawValue);
            record(black, p, legal_b, DrawValue);
            record(black, p, fresh[p], 0);
        }
    const auto classified = Clock::now();

    // 2. propagate
    int rounds = 0;
    for (int d = 0;; ++d) {
        ++rounds;
        bool any = false;
        for (std::size_t wkd = 0; wkd < cells; ++wkd)
            for (std::size_t wrd = 0; wrd < cells; ++wrd) {
                if (wkd == wrd) continue;
                const Square wk = square(wkd), wr = square(wrd);
                const std::size_t p = wkd * cells + wrd;
                Set reach;
                g.king[static_cast<std::size_t>(index(wk))].for_each([&](int to) {
                    if (to != index(wr)) reach |= fresh[pair_of(square_at(to), wr)];
                });
                const int x = file_of(wr), y = rank_of(wr);
                for (const auto& [dx, dy] : {std::array{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    Set passed;
                    for (int tx = x + dx, ty = y + dy; on_board(n, tx, ty); tx += dx, ty += dy) {
                        const Square s = make_square(tx, ty);
                        if (s == wk) break;
                        reach |= fresh[wkd * cells + dense(index(s))] & ~passed;
                        passed.set(index(s));
                    }
                }
                const Set gained = reach & legal_w[p] & ~won[p];
                changed[p] = gained.any();
                if (!changed[p]) continue;
                any = true;
                won[p] |= gained;
                record(white, p, gained, d + 1);
            }
        if (!any) break;
        for (std::size_t p = 0; p < pairs; ++p) {
            if (!changed[p]) {
                fresh[p] = Set{};
                continue;
            }
            fresh[p] = losable[p] & ~lost[p] & ~g.escape(safe[p] & ~won[p]);
            lost[p] |= fresh[p];
            record(black, p, fresh[p], d + 1);
        }
    }
    if (timings) {
        timings->classify = std::chrono::duration<double>(classified - start).count();
        timings->propagate = seconds_since(classified);
        timings->rounds = rounds;
        timings->working_bytes = 6 * pairs * sizeof(Set) + pairs + 2 * pairs * cells;
    }
    return SizedTablebase(n, std::move(white), std::move(black));
}

SizedStats compute_stats(const SizedTablebase& tb, bool classes) {
    SizedStats s;
    const int n = tb.size();
    s.size = n;
    const auto cells = static_cast<std::size_t>(n * n);
    const std::size_t total = cells * cells * cells;
    double sum = 0;
    for (Color side : {Color::White, Color::Black}) {
        const auto& values = tb.values(side);
        auto& histogram = side == Color::White ? s.white_histogram : s.black_histogram;
        const auto k = static_cast<std::size_t>(rookie::index(side));
        for (std::size_t i = 0; i < total; ++i) {
            const std::uint8_t v = values[i];
            if (v == IllegalValue) continue;
            ++s.legal[k];
            if (v == DrawValue) {
                if (side == Color::White) {
                    ++s.white_not_won;
                    continue;
                }
                ++s.draws;
                s.stalemated += count_moves(placement_at(n, i, side)) == 0;
                continue;
            }
            if (histogram.size() <= v) histogram.resize(v + 1u, 0);
            ++histogram[v];
            if (side == Color::White) {
                sum += v;
                s.longest = std::max<int>(s.longest, v);
            } else {
                s.mated += v == 0;
            }
            if (!classes) continue;
            const Position p = placement_at(n, i, side);
            bool representative = true;
            for (Symmetry sym : AllSymmetries)
                if (tb.placement_index(transform(sym, p)) < i) {
                    representative = false;
                    break;
                }
            if (!representative) continue;
            const std::size_t plies = side == Color::White ? 2u * v - 1 : 2u * v;
            if (s.ply_classes.size() <= plies) s.ply_classes.resize(plies + 1, 0);
            ++s.ply_classes[plies];
        }
    }
    s.mean_white_dtm = s.legal[0] ? sum / double(s.legal[0]) : 0;
    return s;
}

}  // namespace rookie::sized
