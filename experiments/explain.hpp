#pragma once
// The explain service: the relational view of one KRK position, on the 8x8 board or an n x n
// one. Its relations, its r-state, every r-action with the moves it stands for (each with the
// DTM after it) and the hand-made strategy's choice, computed once for `rookie explain` (text
// or JSON) and any other caller.
//
//   const Explained x = explain_position("8/8/8/8/8/2k5/8/R3K3 w - - 0 1", 8, "rookie.db", true);
//   if (const auto* e = std::get_if<Explanation>(&x)) ...;  // e->rstate, e->ractions

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/refusal.hpp"
#include "relations/relations.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie {

/// One move an r-action stands for, in the position's given colours, with the DTM after it.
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

/// The relational view of a position.
struct Explanation {
    std::string given_fen;  // as the caller wrote it (JSON)
    std::string fen;        // as parsed, in the given colours (text)
    Probe probe;
    krk::RState rstate = 0;
    std::vector<ExplainedRelation> relations;  // in bit order
    std::vector<ExplainedRAction> ractions;    // in the hand-made order, numbered from 1
    int manual = 0;                            // the hand-made choice: an index into ractions
};

using Explained = std::variant<Refusal, Explanation>;

/// The position `fen` of the size x size board explained, its DTMs from the tablebase of the
/// database at `db` (or one built in memory, saying so on stderr unless `quiet`). Refused (as
/// data) for a FEN that does not parse, or a position without a rook, with the rook's side not
/// to move, or with no legal move.
[[nodiscard]] Explained explain_position(const std::string& fen, int size,
                                         const std::filesystem::path& db, bool quiet);

/// {"fen" (as given), "dtm", "rstate", "relations": [{"name", "holds"}], "ractions": [{"name",
/// "applicable", "moves": [{"uci", "san", "dtm"}]}], "manual"}.
[[nodiscard]] nlohmann::ordered_json explanation_json(const Explanation& e);

}  // namespace rookie
