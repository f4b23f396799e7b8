// `rookie explain`: the relational view of one KRK position (its relations, r-state, the
// r-actions with the moves each stands for and the hand-made choice), and the documented
// tables of a domain's relations and r-actions (`--list`, experiments/domain_docs.hpp). The
// explain service (experiments/explain.hpp) computes the view; this renders it.

#include <variant>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/explain.hpp"
#include "experiments/registry.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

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
    if (!domain)
        return fail("explain", ExitCode::Usage, fmt::format("unknown domain '{}'", o.domain));
    if (o.list) {
        fmt::print("{}", domain->tables(o.markdown ? DocFormat::Markdown : DocFormat::Text));
        return code(ExitCode::Success);
    }
    if (domain->id != DomainId::Krk)
        return fail("explain", ExitCode::Usage,
                    fmt::format("--domain {} lists its tables: add --list", domain->name));
    const Explained x =
        explain_position(o.fen, o.size, store::database_path(o.db), o.quiet || o.json);
    if (const auto* refusal = std::get_if<Refusal>(&x)) return refuse("explain", *refusal);
    const auto& e = std::get<Explanation>(x);
    if (o.json)
        print_json(explanation_json(e));
    else
        print_text(e);
    return code(ExitCode::Success);
}

}  // namespace rookie
