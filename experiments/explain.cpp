#include "experiments/explain.hpp"

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "experiments/tablebase_source.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

Refusal not_krk() {
    return Refusal::data(
        "relations are defined for K+R vs K with the rook's side to move and a legal move");
}

template <class T>
Json value_or_null(const std::optional<T>& x) {
    return x ? Json(*x) : Json(nullptr);
}

// The r-state, relations and r-actions of a position on either board; `moves_of(r)` gives an
// applicable r-action's moves, each with the DTM after it.
template <class P, class A, class MovesOf>
void explain_relations(Explanation& e, const P& p, const A& a, const MovesOf& moves_of) {
    e.rstate = krk::rstate(p, a);
    e.manual = krk::manual_choice(p, a, e.rstate);
    for (const auto& r : krk::relation_table())
        e.relations.push_back({r.name, r.meaning, krk::holds(e.rstate, r.relation)});
    for (const auto& r : krk::raction_table()) {
        ExplainedRAction action{r.name, krk::applicable(r, e.rstate), {}};
        if (action.applicable) action.moves = moves_of(r);
        e.ractions.push_back(std::move(action));
    }
}

Explanation explain(const OrientedPosition& parsed, const std::string& given_fen,
                    const Tablebase& tb) {
    const Position& p = parsed.position;
    const krk::Analysis a = krk::analyse(p);
    Explanation e{given_fen, parsed.original_fen(), tb.probe(p), 0, {}, {}, 0};
    explain_relations(e, p, a, [&](const krk::RActionInfo& r) {
        std::vector<ExplainedMove> moves;
        for (Move m : r.instantiate(p, a))
            moves.push_back(
                {to_uci(parsed.to_original(m)), to_san(parsed, m), tb.probe(make_move(p, m))});
        return moves;
    });
    return e;
}

// The same on the n x n board (the rook is white's there, so no colours to flip back).
Explanation explain(const sized::Position& p, const std::string& given_fen,
                    const sized::SizedTablebase& tb) {
    const krk::SizedAnalysis a = krk::analyse(p);
    Explanation e{given_fen, sized::to_fen(p), tb.probe(p), 0, {}, {}, 0};
    explain_relations(e, p, a, [&](const krk::RActionInfo& r) {
        std::vector<ExplainedMove> moves;
        for (sized::Move m : r.moves_of(p, a))
            moves.push_back(
                {sized::to_uci(m), sized::to_san(p, m), tb.probe(sized::make_move(p, m))});
        return moves;
    });
    return e;
}

Explained explain_sized(const std::string& fen, int size, const std::filesystem::path& db,
                        bool quiet) {
    const auto p = sized::parse_fen(fen, size);
    if (!p) return Refusal::data("bad FEN: " + p.error());
    if (!p->has_rook() || p->side_to_move != Color::White || sized::count_moves(*p) == 0)
        return not_krk();
    const auto tb = load_sized_tablebase(db, size, quiet);
    return explain(*p, fen, tb);
}

}  // namespace

Explained explain_position(const std::string& fen, int size, const std::filesystem::path& db,
                           bool quiet) {
    if (size != 8) return explain_sized(fen, size, db, quiet);
    const auto parsed = parse_fen_oriented(fen);
    if (!parsed) return Refusal::data("bad FEN: " + parsed.error());
    const Position& p = parsed->position;
    if (!p.has_rook() || p.side_to_move != Color::White || count_moves(p) == 0) return not_krk();
    const Tablebase tb = load_tablebase(db, quiet);
    return explain(*parsed, fen, tb);
}

Json explanation_json(const Explanation& e) {
    Json relations = Json::array();
    for (const auto& r : e.relations) relations.push_back({{"name", r.name}, {"holds", r.holds}});
    Json ractions = Json::array();
    for (const auto& r : e.ractions) {
        Json moves = Json::array();
        for (const auto& m : r.moves)
            moves.push_back({{"uci", m.uci}, {"san", m.san}, {"dtm", value_or_null(m.after.dtm)}});
        ractions.push_back({{"name", r.name}, {"applicable", r.applicable}, {"moves", moves}});
    }
    Json j;
    j["fen"] = e.given_fen;
    j["dtm"] = value_or_null(e.probe.dtm);
    j["rstate"] = e.rstate;
    j["relations"] = std::move(relations);
    j["ractions"] = std::move(ractions);
    j["manual"] = e.ractions[static_cast<std::size_t>(e.manual)].name;
    return j;
}

}  // namespace rookie
