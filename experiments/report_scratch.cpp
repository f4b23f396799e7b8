// The report's "Learned from scratch" section: every stored representation learned from the
// candidate pool alone (`rookie rspace scratch --name`, docs/learner.md), played exactly on 8x8
// against the random king and, bare, against the optimal defender, beside the hand-made
// strategy and the optimum.

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "domains/krk/policies.hpp"
#include "domains/krk/scratch.hpp"
#include "experiments/report.hpp"
#include "experiments/report_sections.hpp"
#include "experiments/rspace_scratch.hpp"
#include "experiments/strategies.hpp"
#include "store/rookie_db.hpp"
#include "store/scratch_table.hpp"

namespace rookie {

namespace {

// Every merged database's rows; a name met again in a later database is that policy again.
std::vector<std::pair<std::filesystem::path, store::ScratchPolicyRow>> stored_scratch(
    const ReportInput& in) {
    std::vector<std::pair<std::filesystem::path, store::ScratchPolicyRow>> out;
    std::set<std::string> names;
    for (const auto& path : in.dbs)
        if (auto db = store::open_for_reading(path))
            for (auto& row : store::list_scratch_policies(*db))
                if (names.insert(row.name).second) out.emplace_back(path, std::move(row));
    return out;
}

std::string scratch_row(const store::ScratchPolicyRow& row, const krk::ScratchPolicy& p,
                        StrategyContext& ctx) {
    const MovePolicy policy = krk::scratch_move_policy(ctx.graph(), ctx.black_pool(), p);
    const ExactEvaluation random =
        evaluate_exact(ctx.graph(), policy, Defender::Random, PolicySymmetry::Symmetric);
    const ExactEvaluation optimal =
        evaluate_exact(ctx.graph(), policy, Defender::Optimal, PolicySymmetry::Symmetric);
    return fmt::format("| {} | {}x{} | {} | {} | {} | {} | {:.5f} | {} |\n", row.name, row.size,
                       row.size, grouped(long(row.games)), row.seed, p.tree.splits(),
                       random.forced_draw_starts ? "loops" : fixed(random.mean_white_moves, 3),
                       random.draw_probability_mean, grouped(long(optimal.forced_draw_starts)));
}

}  // namespace

void scratch_report(ReportInput& in, ReportOutput& out) {
    const auto rows = stored_scratch(in);
    if (rows.empty() || !in.krk) return;
    StrategyContext& ctx = *in.krk;
    std::string md =
        "\n## Learned from scratch\n\n"
        "Representations learned from the candidate pool alone (`rookie rspace scratch "
        "--name`): a tree of pool predicates over the positions after white's moves, whose "
        "leaves are the r-actions, and their values, learned from played games only. Each is "
        "played here on 8x8, exactly over all starts, bare (no shield): against the random king "
        "(the mean and the draw probability: it can lose the rook) and against the optimal "
        "defender (the starts it holds to a draw).\n\n"
        "| policy | learned on | games | seed | splits | mean, random king | draw probability | "
        "starts held by the optimal defender |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [path, row] : rows) {
        try {
            const StoredScratch s = load_scratch(path, row.name);
            md += scratch_row(row, s.policy, ctx);
        } catch (const std::runtime_error& e) {
            md += fmt::format("| {} | {}x{} | {} | {} | - | refused: {} | - | - |\n", row.name,
                              row.size, row.size, grouped(long(row.games)), row.seed, e.what());
        }
        progress(in, "evaluated the scratch policy " + row.name);
    }
    md += fmt::format("\nBeside them: the hand-made strategy {}, the optimum {} (expectimax).\n\n",
                      fixed(evaluate_exact(ctx.graph(), krk::manual_policy(), Defender::Random,
                                           PolicySymmetry::Symmetric)
                                .mean_white_moves,
                            3),
                      fixed(ctx.optimum(), 3));
    out.md += md;
}

}  // namespace rookie
