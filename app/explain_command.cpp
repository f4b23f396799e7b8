// `rookie explain`: the relational view of one KRK position (its relations, r-state, the
// r-actions with the moves each stands for and the hand-made choice), and the documented
// tables of a domain's relations and r-actions (`--list`, experiments/domain_docs.hpp).

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "experiments/domain_docs.hpp"
#include "experiments/registry.hpp"
#include "experiments/tablebase_source.hpp"
#include "ractions/ractions.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// One move an r-action stands for, in the position's given colours, with the DTM after it.
struct ExplainedMove {
    std::string uci, san;
    Probe after;
};

struct ExplainedRAction {
    std::string_view name;
    bool applicable = false;
    std::vector<ExplainedMove> moves;  // none when not applicable
};

struct ExplainedRelation {
    std::string_view name, meaning;
    bool holds = false;
};

// The relational view of a position, computed once and rendered as text or JSON.
struct Explanation {
    std::string given_fen;  // as the user wrote it (JSON)
    std::string fen;        // as parsed, in the given colours (text)
    Probe probe;
    krk::RState rstate = 0;
    std::vector<ExplainedRelation> relations;  // in bit order
    std::vector<ExplainedRAction> ractions;    // in the hand-made order, numbered from 1
    int manual = 0;                            // the hand-made choice: an index into ractions
};

Explanation explain(const OrientedPosition& parsed, const std::string& given_fen,
                    const Tablebase& tb) {
    const Position& p = parsed.position;
    const krk::Analysis a = krk::analyse(p);
    Explanation e;
    e.given_fen = given_fen;
    e.fen = parsed.original_fen();
    e.probe = tb.probe(p);
    e.rstate = krk::rstate(p, a);
    e.manual = krk::manual_choice(p, a, e.rstate);
    for (const auto& r : krk::relation_table())
        e.relations.push_back({r.name, r.meaning, krk::holds(e.rstate, r.relation)});
    for (const auto& r : krk::raction_table()) {
        ExplainedRAction action{r.name, krk::applicable(r, e.rstate), {}};
        if (action.applicable)
            for (Move m : r.instantiate(p, a))
                action.moves.push_back(
                    {to_uci(parsed.to_original(m)), to_san(parsed, m), tb.probe(make_move(p, m))});
        e.ractions.push_back(std::move(action));
    }
    return e;
}

// The same on the n x n board (the rook is white's there, so no colours to flip back).
Explanation explain(const sized::Position& p, const std::string& given_fen,
                    const sized::SizedTablebase& tb) {
    const krk::SizedAnalysis a = krk::analyse(p);
    Explanation e;
    e.given_fen = given_fen;
    e.fen = sized::to_fen(p);
    e.probe = tb.probe(p);
    e.rstate = krk::rstate(p, a);
    e.manual = krk::manual_choice(p, a, e.rstate);
    for (const auto& r : krk::relation_table())
        e.relations.push_back({r.name, r.meaning, krk::holds(e.rstate, r.relation)});
    for (const auto& r : krk::raction_table()) {
        ExplainedRAction action{r.name, krk::applicable(r, e.rstate), {}};
        if (action.applicable)
            for (sized::Move m : r.moves_of(p, a))
                action.moves.push_back(
                    {sized::to_uci(m), sized::to_san(p, m), tb.probe(sized::make_move(p, m))});
        e.ractions.push_back(std::move(action));
    }
    return e;
}

Json to_json(const Explanation& e) {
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

void print_text(const Explanation& e) {
    fmt::print("{}  ({})\n\n", e.fen, describe(e.probe));
    fmt::print("relations (r-state {:#09x}):\n", e.rstate);
    for (const auto& r : e.relations)
        fmt::print("  [{}] {:<18} {}\n", r.holds ? 'x' : ' ', r.name, r.meaning);
    fmt::print("\nr-actions (hand-made order; moves with the DTM after them):\n");
    for (std::size_t k = 0; k < e.ractions.size(); ++k) {
        const auto& r = e.ractions[k];
        std::string line = fmt::format("  {:>2} {:<18}", k + 1, r.name);
        if (!r.applicable) {
            fmt::print("{} not applicable\n", line);
            continue;
        }
        if (r.moves.empty()) line += " applicable, no move";
        for (const auto& m : r.moves)
            line +=
                fmt::format(" {} ({}, {})", m.san, m.uci,
                            m.after.dtm ? fmt::format("dtm {}", *m.after.dtm) : describe(m.after));
        const bool manual = k == static_cast<std::size_t>(e.manual);
        fmt::print("{}{}\n", line, manual ? "   <- manual" : "");
    }
    fmt::print("\nmanual strategy: {}\n", e.ractions[static_cast<std::size_t>(e.manual)].name);
}

}  // namespace

int run_explain(const ExplainOptions& o) {
    const DomainSpec* domain = find_domain(o.domain);
    if (!domain) {
        fmt::print(stderr, "rookie explain: unknown domain '{}'\n", o.domain);
        return code(ExitCode::Usage);
    }
    if (o.list) {
        fmt::print("{}", domain->tables(o.markdown ? DocFormat::Markdown : DocFormat::Text));
        return code(ExitCode::Success);
    }
    if (domain->id != DomainId::Krk) {
        fmt::print(stderr, "rookie explain: --domain {} lists its tables: add --list\n",
                   domain->name);
        return code(ExitCode::Usage);
    }
    const std::string not_krk =
        "rookie explain: relations are defined for K+R vs K with the rook's side to move and a "
        "legal move\n";
    if (o.size != 8) {
        const auto p = sized::parse_fen(o.fen, o.size);
        if (!p) {
            fmt::print(stderr, "rookie explain: bad FEN: {}\n", p.error());
            return code(ExitCode::Data);
        }
        if (!p->has_rook() || p->side_to_move != Color::White || sized::count_moves(*p) == 0) {
            fmt::print(stderr, "{}", not_krk);
            return code(ExitCode::Data);
        }
        const auto tb = load_sized_tablebase(store::database_path(o.db), o.size, o.quiet || o.json);
        const Explanation e = explain(*p, o.fen, tb);
        if (o.json)
            print_json(to_json(e));
        else
            print_text(e);
        return code(ExitCode::Success);
    }
    const auto parsed = parse_fen_oriented(o.fen);
    if (!parsed) {
        fmt::print(stderr, "rookie explain: bad FEN: {}\n", parsed.error());
        return code(ExitCode::Data);
    }
    const Position& p = parsed->position;
    if (!p.has_rook() || p.side_to_move != Color::White || count_moves(p) == 0) {
        fmt::print(stderr, "{}", not_krk);
        return code(ExitCode::Data);
    }
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet || o.json);
    const Explanation e = explain(*parsed, o.fen, tb);
    if (o.json)
        print_json(to_json(e));
    else
        print_text(e);
    return code(ExitCode::Success);
}

}  // namespace rookie
