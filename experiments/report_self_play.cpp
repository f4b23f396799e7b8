// The report's "Self-play" section: every stored learned defender (`rookie selfplay --name`,
// `train --self-play`; docs/learner.md) with the white it learned with, both evaluated exactly
// on 8x8: white bare against the random king and the optimal defender, and the starts the
// defender holds against that white beside what the optimal defender holds.

#include <set>

#include <fmt/format.h>

#include "domains/krk/learned.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "experiments/self_play.hpp"
#include "experiments/strategies.hpp"
#include "store/defender_table.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// Every merged database's defenders; a name met again in a later database is that one again.
std::vector<std::pair<std::filesystem::path, store::DefenderPolicyRow>> stored_defenders(
    const ReportInput& in) {
    std::vector<std::pair<std::filesystem::path, store::DefenderPolicyRow>> out;
    std::set<std::string> names;
    for (const auto& path : in.dbs)
        if (auto db = store::open_for_reading(path))
            for (auto& row : store::list_defender_policies(*db))
                if (names.insert(row.name).second) out.emplace_back(path, std::move(row));
    return out;
}

// The white policy stored with defender NAME-black: NAME, from this report's policies or else
// from the defender's own database (a report of chosen policies still plays it); nullopt when
// there is none.
std::optional<store::StoredPolicy> white_of(const ReportInput& in,
                                            const std::filesystem::path& path,
                                            const std::string& defender) {
    const std::string suffix = "-black";
    if (defender.size() <= suffix.size() ||
        defender.compare(defender.size() - suffix.size(), suffix.size(), suffix) != 0)
        return std::nullopt;
    const std::string name = defender.substr(0, defender.size() - suffix.size());
    for (const auto& p : in.policies)
        if (p.info.name == name) return p;
    try {
        return load_policy(path, name, spec_of(DomainId::Krk));
    } catch (const std::runtime_error&) {
        return std::nullopt;
    }
}

std::string defender_row(const std::filesystem::path& path, const store::DefenderPolicyRow& row,
                         const store::StoredPolicy& white, StrategyContext& ctx) {
    const StoredDefender d = load_defender(path, row.name);
    const learn::QTable q = from_policy(white);
    const MovePolicy policy = krk::learned_policy(q, ctx.tables());
    const ExactEvaluation random = evaluate_exact(ctx.graph(), policy, Defender::Random);
    const ExactEvaluation optimal = evaluate_exact(ctx.graph(), policy, Defender::Optimal);
    const ExactEvaluation held =
        evaluate_exact(ctx.graph(), policy, defender_choice(ctx.graph(), d));
    return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", row.name, row.view,
                       grouped(long(row.games)), row.seed, white.info.name,
                       fixed(random.mean_white_moves, 3), grouped(long(optimal.forced_draw_starts)),
                       optimal.forced_draw_starts ? "-" : fixed(optimal.mean_white_moves, 2),
                       grouped(long(held.forced_draw_starts)));
}

}  // namespace

void self_play_report(ReportInput& in, ReportOutput& out) {
    const auto rows = stored_defenders(in);
    if (rows.empty() || !in.krk) return;
    StrategyContext& ctx = *in.krk;
    std::string md =
        "\n## Self-play\n\n"
        "Every stored learned defender (`rookie selfplay --name P` or `train --self-play --name "
        "P` store white as `P` and the defender as `P-black`) with the white it learned with, "
        "exactly over all starts on 8x8: white bare (no shield) against the random king and "
        "against the optimal defender (the starts it holds to a draw, and the mean over the "
        "others), and the starts the learned defender holds against that white. The optimal "
        "defender holds every start any defender holds.\n\n"
        "| defender | view | games | seed | white | white, random king | held by the optimal "
        "defender | white, optimal defender | held by the learned defender |\n"
        "|---|---|---:|---:|---|---:|---:|---:|---:|\n";
    for (const auto& [path, row] : rows) {
        const std::optional<store::StoredPolicy> white = white_of(in, path, row.name);
        if (row.size != 8 || !white) {
            md += fmt::format(
                "| {} | {} | {} | {} | {} | - | - | - | - |\n", row.name, row.view,
                grouped(long(row.games)), row.seed,
                row.size != 8 ? fmt::format("learned on {}x{}", row.size, row.size) : "not stored");
            continue;
        }
        try {
            md += defender_row(path, row, *white, ctx);
        } catch (const std::runtime_error& e) {
            md += fmt::format("| {} | {} | {} | {} | {} | refused: {} | - | - | - |\n", row.name,
                              row.view, grouped(long(row.games)), row.seed, white->info.name,
                              e.what());
        }
        progress(in, "evaluated the defender " + row.name);
    }
    out.md += md + "\n";
}

}  // namespace rookie
