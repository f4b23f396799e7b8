#include "serve/lichess.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"

namespace rookie::serve {

namespace {

using Json = nlohmann::ordered_json;

struct Value {
    const char* category = "draw";
    std::optional<int> dtm;  // signed plies, the side to move's view
    bool checkmate = false, stalemate = false, insufficient = false;
};

// The value of p for its side to move from the table's probe, whose DTM counts the moves of
// the side with the rook (white in p). is_checkmate and is_stalemate are found for either
// board's position by argument-dependent lookup.
template <class P, class Table>
Value value_of(const Table& tb, const P& p) {
    Value v;
    v.insufficient = !p.has_rook();
    v.checkmate = is_checkmate(p);
    v.stalemate = !v.checkmate && is_stalemate(p);
    const Probe probe = tb.probe(p);
    if (v.checkmate) {
        v.category = "loss";
        v.dtm = 0;
    } else if (probe.outcome == Outcome::Win && probe.dtm) {
        const bool rook_to_move = p.side_to_move == Color::White;
        v.category = rook_to_move ? "win" : "loss";
        v.dtm = rook_to_move ? 2 * *probe.dtm - 1 : -2 * *probe.dtm;
    }
    return v;
}

// Lichess's fields of a value, in Lichess's order (the move's own fields come first).
void put_value(Json& j, const Value& v) {
    const Json dtm = v.dtm ? Json(*v.dtm) : Json(nullptr);
    const int dtz = v.dtm ? *v.dtm : 0;
    j["checkmate"] = v.checkmate;
    j["stalemate"] = v.stalemate;
    j["variant_win"] = false;
    j["variant_loss"] = false;
    j["insufficient_material"] = v.insufficient;
    j["dtz"] = dtz;
    j["precise_dtz"] = dtz;
    j["dtm"] = dtm;
    j["category"] = v.category;
}

// How good a move is for the mover, from its value for the opponent: smaller is better (a
// mate first, then the opponent's quickest loss, a draw, the opponent's slowest win).
std::pair<int, int> rank_for_mover(const Value& after) {
    const std::string_view c = after.category;
    if (c == "loss") return {0, after.checkmate ? -1 : -*after.dtm};
    if (c == "draw") return {1, 0};
    return {2, -*after.dtm};
}

struct MoveRow {
    std::string uci, san;
    Value after;
    bool zeroing = false;
};

Json answer(const Value& v, std::vector<MoveRow> rows) {
    std::stable_sort(rows.begin(), rows.end(), [](const MoveRow& a, const MoveRow& b) {
        const auto ra = rank_for_mover(a.after), rb = rank_for_mover(b.after);
        return ra != rb ? ra < rb : a.uci < b.uci;
    });
    Json j;
    put_value(j, v);
    Json moves = Json::array();
    for (const MoveRow& r : rows) {
        Json m{{"uci", r.uci}, {"san", r.san}, {"zeroing", r.zeroing}};
        put_value(m, r.after);
        moves.push_back(std::move(m));
    }
    j["moves"] = std::move(moves);
    return j;
}

}  // namespace

LichessAnswer lichess_probe(const Tablebase& tb, const std::string& fen) {
    const auto parsed = parse_fen_oriented(fen);
    if (!parsed) return {{}, parsed.error()};
    const Position& p = parsed->position;
    std::vector<MoveRow> rows;
    for (Move m : legal_moves(p)) {
        const Position q = make_move(p, m);
        rows.push_back({to_uci(parsed->to_original(m)), to_san(*parsed, m), value_of(tb, q),
                        p.has_rook() && !q.has_rook()});
    }
    return {answer(value_of(tb, p), std::move(rows)), std::nullopt};
}

LichessAnswer lichess_probe(const sized::SizedTablebase& tb, const std::string& fen) {
    const auto parsed = sized::parse_fen(fen, tb.size());
    if (!parsed) return {{}, parsed.error()};
    const sized::Position& p = *parsed;
    std::vector<MoveRow> rows;
    for (sized::Move m : sized::legal_moves(p)) {
        const sized::Position q = sized::make_move(p, m);
        rows.push_back({sized::to_uci(m), sized::to_san(p, m), value_of(tb, q),
                        p.has_rook() && !q.has_rook()});
    }
    return {answer(value_of(tb, p), std::move(rows)), std::nullopt};
}

}  // namespace rookie::serve
