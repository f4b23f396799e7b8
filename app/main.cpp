// The `rookie` command line. CLI11 is confined to this translation unit (it compiles slowly);
// the subcommands themselves live in *_command.cpp behind app/commands.hpp.

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/strategies.hpp"
#include "store/database.hpp"

#ifndef ROOKIE_VERSION
#define ROOKIE_VERSION "unknown"
#endif

namespace {

using rookie::code;
using rookie::ExitCode;

// CLI11's messages, reduced to the one line rookie promises on stderr.
int usage_error(const CLI::App& app, const CLI::Error& e) {
    std::string where = app.get_name();
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    fmt::print(stderr, "{}: {} (see '{} --help')\n", app.get_name(), e.what(), where);
    return code(ExitCode::Usage);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "rookie: a King+Rook vs King engine, tablebase and relational reinforcement learner",
        "rookie"};
    app.set_version_flag("--version", std::string("rookie ") + ROOKIE_VERSION);
    app.require_subcommand(0, 1);
    app.fallthrough(false);

    rookie::PerftOptions perft;
    auto* perft_cmd = app.add_subcommand("perft",
                                         "Count leaf nodes of the legal move tree "
                                         "(Stockfish-compatible)");
    perft_cmd->add_option("fen", perft.fen, "Position in FEN (either side may own the rook)")
        ->required();
    perft_cmd->add_option("depth", perft.depth, "Depth in plies")
        ->required()
        ->check(CLI::Range(0, 20));
    perft_cmd->add_flag("--divide", perft.divide, "Print the count below each root move");

    rookie::BenchOptions bench;
    auto* bench_cmd = app.add_subcommand("bench", "Speed figures, one line each");
    bench_cmd
        ->add_option("what", bench.what,
                     "Which benchmark: perft, tablebase, relations, train or all")
        ->check(CLI::IsMember({"perft", "tablebase", "relations", "train", "all"}))
        ->capture_default_str();
    bench_cmd->add_option("--depth", bench.perft_depth, "Perft depth")
        ->check(CLI::Range(1, 10))
        ->capture_default_str();
    bench_cmd->add_option("--repeat", bench.repeat, "Runs per measurement (the median is shown)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    bool no_stockfish = false;
    bench_cmd->add_flag("--no-stockfish", no_stockfish, "Do not time Stockfish beside rookie");
    bench_cmd->add_flag("--json", bench.json, "One JSON document on stdout");

    auto* demo_cmd =
        app.add_subcommand("demo", "The paper's experiments end to end (the main job)");

    // rookie tablebase build|probe|verify|stats
    rookie::TablebaseOptions tablebase;
    auto* tb_cmd =
        app.add_subcommand("tablebase", "Build, probe, verify and describe the KRK tablebase");
    tb_cmd->require_subcommand(1);
    auto add_db = [](CLI::App* cmd, std::optional<std::string>& db) {
        cmd->add_option("--db", db, "Database file (default: $ROOKIE_DB, else rookie.db)");
    };
    auto* tb_build =
        tb_cmd->add_subcommand("build", "Solve KRK by retrograde analysis and store it");
    auto* tb_probe = tb_cmd->add_subcommand(
        "probe", "Value and best moves of positions (FEN arguments, or one FEN per line on stdin)");
    auto* tb_verify = tb_cmd->add_subcommand(
        "verify", "Check the tablebase: Bellman consistency, optionally Gaviota and krkopt");
    auto* tb_stats =
        tb_cmd->add_subcommand("stats", "Counts and DTM histograms beside REFERENCE.md");
    for (CLI::App* cmd : {tb_build, tb_probe, tb_verify, tb_stats}) {
        add_db(cmd, tablebase.db);
        cmd->add_flag("--json", tablebase.json, "JSON on stdout");
        cmd->add_flag("--quiet", tablebase.quiet, "No notes on stderr");
        cmd->callback([cmd, &tablebase] { tablebase.action = cmd->get_name(); });
    }
    tb_probe->add_option("fen", tablebase.fens, "Positions in FEN (default: read stdin)");
    tb_verify->add_option("--gaviota", tablebase.gaviota,
                          "Also compare every position with the Gaviota tables in this directory "
                          "(e.g. /usr/share/gaviotatb/gtb4)");
    tb_verify->add_option("--krkopt", tablebase.krkopt,
                          "Also check the UCI krkopt data set row by row (e.g. krkopt.data)");

    // rookie eval
    rookie::EvalOptions eval;
    std::vector<std::string> strategy_names;
    std::string strategy_help = "White's strategy:";
    for (const auto& s : rookie::strategies()) {
        strategy_names.emplace_back(s.name);
        strategy_help += fmt::format(" {} ({});", s.name, s.description);
    }
    auto* eval_cmd = app.add_subcommand(
        "eval",
        "Evaluate a strategy: exactly over all 175,168 starts (default), or by the "
        "paper's protocol of played games (--positions N --repeat R --seed S); with --domain "
        "grid or taxi, a learned policy's greedy steps against the optimum");
    eval_cmd->add_option("--domain", eval.domain, "krk, or grid or taxi (a policy learned there)")
        ->check(CLI::IsMember({"krk", "grid", "taxi"}))
        ->capture_default_str();
    eval_cmd->add_option("--size", eval.size,
                         "grid: play on this WxH grid (default the one it learned on)");
    eval_cmd
        ->add_option("--variant", eval.variant,
                     "taxi: play on this variant (default the one it learned on)")
        ->check(CLI::IsMember({"classic", "augmented", "modified"}));
    eval_cmd->add_option("--paths", eval.paths, "grid, taxi: also show N greedy episodes")
        ->check(CLI::Range(0, 1000));
    eval_cmd->add_option("--strategy", eval.strategy, strategy_help)
        ->check(CLI::IsMember(strategy_names))
        ->capture_default_str();
    eval_cmd
        ->add_option("--defender", eval.defender,
                     "Black: random (uniform over legal moves) or optimal (exact: maximises "
                     "this strategy's expected moves; played: the tablebase's longest "
                     "resistance)")
        ->check(CLI::IsMember({"random", "optimal"}))
        ->capture_default_str();
    bool exact = false;
    auto* exact_flag = eval_cmd->add_flag("--exact", exact, "Exact over all starts (the default)");
    auto* positions_opt =
        eval_cmd->add_option("--positions", eval.positions, "Random starts of the paper's protocol")
            ->check(CLI::Range(1, 10'000'000));
    eval_cmd->add_option("--repeat", eval.repeat, "Games per start in the paper's protocol")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    eval_cmd->add_option("--seed", eval.seed, "Seed of the starts and of every random choice")
        ->capture_default_str();
    exact_flag->excludes(positions_opt);
    eval_cmd->add_option("--pgn", eval.pgn, "With --positions: write every game to this PGN file");
    eval_cmd->add_option("--policy", eval.policy,
                         "With --strategy learned, or --domain grid|taxi: the policy (default "
                         "the domain's newest)");
    add_db(eval_cmd, eval.db);
    eval_cmd->add_flag("--json", eval.json, "One JSON object on stdout");
    eval_cmd->add_flag("--quiet", eval.quiet, "No notes on stderr");

    // rookie train, rookie policies
    rookie::TrainOptions train;
    auto* train_cmd = app.add_subcommand(
        "train", "Self-play rQ-learning (Watkins's Q(lambda) by default), stored as a policy");
    train_cmd
        ->add_option("--domain", train.domain,
                     "Learning domain: krk, grid (the paper's section 4) or taxi (section 4.1)")
        ->check(CLI::IsMember({"krk", "grid", "taxi"}))
        ->capture_default_str();
    train_cmd
        ->add_option("--episodes,--games", train.episodes,
                     "Episodes to train up to (default: krk 5000, grid 100, taxi 500)")
        ->check(CLI::Range(1L, 1'000'000'000L));
    train_cmd->add_option("--seed", train.seed, "Seed of every random choice")
        ->capture_default_str();
    train_cmd->add_option(
        "--name", train.name,
        "Policy name (default krk-<defender>-s<seed>, grid-<size>[-flat]-s<seed>, "
        "taxi-<variant>[-flat]-s<seed>)");
    train_cmd->add_option("--defender", train.defender, "krk: black random (the paper) or optimal")
        ->check(CLI::IsMember({"random", "optimal"}))
        ->capture_default_str();
    train_cmd->add_option("--size", train.size, "grid: the grid's size WxH")->capture_default_str();
    train_cmd
        ->add_option("--variant", train.variant,
                     "taxi: classic (Taxi-v3), augmented (a row on top) or modified (augmented, "
                     "two more walls, a fifth rank)")
        ->check(CLI::IsMember({"classic", "augmented", "modified"}))
        ->capture_default_str();
    train_cmd
        ->add_option("--baseline", train.baseline,
                     "grid, taxi: flat = ordinary one-step Q-learning over the primitive states "
                     "and actions, the baseline")
        ->check(CLI::IsMember({"none", "flat"}))
        ->capture_default_str();
    train_cmd->add_option("--alpha", train.alpha, "Step size of the constant schedule")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    train_cmd
        ->add_option("--alpha-schedule", train.schedule,
                     "visits: max(alpha-min, 1/n) with n the pair's visits (krk's default); "
                     "constant: --alpha throughout (the paper; grid's and taxi's default)")
        ->check(CLI::IsMember({"constant", "visits"}));
    train_cmd->add_option("--alpha-min", train.alpha_min, "Floor of the visits schedule")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    train_cmd->add_option("--gamma", train.gamma, "Discount (default: krk 0.9, grid and taxi 0.99)")
        ->check(CLI::Range(0.0, 1.0));
    train_cmd->add_option("--epsilon", train.epsilon, "Exploration rate")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    train_cmd->add_option("--lambda", train.lambda, "Trace decay of Q(lambda)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    train_cmd->add_flag("--one-step", train.one_step,
                        "One-step rQ-learning exactly as the paper's Table 1");
    train_cmd->add_option("--q0", train.q0, "Initial Q of every pair")->capture_default_str();
    train_cmd->add_option("--runs", train.runs, "Independent runs (seeds S, S+1, ...), in parallel")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    train_cmd
        ->add_option("--checkpoint-every", train.checkpoint_every, "Episodes between checkpoints")
        ->check(CLI::Range(1L, 1'000'000'000L))
        ->capture_default_str();
    train_cmd
        ->add_option("--curve-every", train.curve_every,
                     "Episodes per learning-curve point (default: krk 500, grid 1, taxi 10)")
        ->check(CLI::Range(1L, 1'000'000'000L));
    add_db(train_cmd, train.db);
    train_cmd->add_flag("--resume", train.resume,
                        "Continue the named policy from its last checkpoint");
    train_cmd->add_flag("--json", train.json, "One JSON document on stdout");
    train_cmd->add_flag("--no-progress", train.no_progress, "No progress on stderr");
    train_cmd->add_flag("--quiet", train.quiet, "No notes or progress on stderr");

    // rookie report
    rookie::ReportOptions report;
    auto* report_cmd = app.add_subcommand(
        "report",
        "The comparison report: Markdown with SVG plots and CSV files (tablebase, every strategy "
        "exactly, learning curves, the r-space, grid and taxi)");
    report_cmd->add_option("--out", report.out, "Directory to write report.md and its files to")
        ->capture_default_str();
    add_db(report_cmd, report.db);
    report_cmd->add_option("--policy", report.policies,
                           "KRK policies to include (repeatable; default every stored one)");
    report_cmd
        ->add_option("--strategy", report.strategies,
                     "Built-in strategies to include: random, tablebase, expectimax (repeatable; "
                     "default all; the hand-made one is always there)")
        ->check(CLI::IsMember({"random", "manual", "tablebase", "expectimax"}));
    report_cmd->add_option("--seed", report.seed, "Seed of the protocol games and example paths")
        ->capture_default_str();
    report_cmd->add_flag("--quiet", report.quiet, "No progress on stderr");

    rookie::PoliciesOptions policies;
    auto* policies_cmd = app.add_subcommand("policies", "The stored policies");
    add_db(policies_cmd, policies.db);
    policies_cmd->add_flag("--json", policies.json, "JSON on stdout");

    auto* uci_cmd = app.add_subcommand("uci", "UCI engine on stdin/stdout (for chess GUIs)");

    rookie::PlayOptions play;
    auto* play_cmd =
        app.add_subcommand("play", "Play KRK against rookie in the console (or through a pipe)");
    play_cmd->add_option("--as", play.as, "white: attack against perfect defence; black: defend")
        ->check(CLI::IsMember({"white", "black"}))
        ->capture_default_str();
    play_cmd->add_option("--strategy", play.strategy, "rookie's strategy when it attacks")
        ->check(CLI::IsMember(strategy_names))
        ->capture_default_str();
    play_cmd->add_option("--policy", play.policy,
                         "With --strategy learned: the policy (default the newest)");
    play_cmd->add_option("--fen", play.fen, "Start position (default: a random one)");
    play_cmd->add_option("--seed", play.seed, "Seed of random starts and choices")
        ->capture_default_str();
    play_cmd->add_flag("--ascii", play.ascii,
                       "Draw the board with letters instead of Unicode pieces");
    add_db(play_cmd, play.db);

    // rookie explain, rookie rspace
    rookie::ExplainOptions explain;
    auto* explain_cmd = app.add_subcommand(
        "explain", "The relations, r-state and r-actions of a position, with each move's DTM");
    explain_cmd->add_option("fen", explain.fen, "Position in FEN, the rook's side to move");
    explain_cmd->add_flag("--list", explain.list, "List the relations and r-actions instead");
    explain_cmd
        ->add_option("--domain", explain.domain,
                     "Whose relations and r-actions: krk, grid or taxi (with --list)")
        ->check(CLI::IsMember({"krk", "grid", "taxi"}))
        ->capture_default_str();
    explain_cmd->add_flag("--markdown", explain.markdown,
                          "With --list: the Markdown of docs/relations.md");
    add_db(explain_cmd, explain.db);
    explain_cmd->add_flag("--json", explain.json, "One JSON object on stdout");
    explain_cmd->add_flag("--quiet", explain.quiet, "No notes on stderr");

    rookie::RSpaceOptions rspace;
    auto* rspace_cmd = app.add_subcommand(
        "rspace", "Size of the r-space over all positions and where well-definedness fails");
    rspace_cmd->add_flag("--json", rspace.json, "One JSON object on stdout");
    auto* optimize_cmd = rspace_cmd->add_subcommand(
        "optimize",
        "The best r-space policy by policy iteration over the exact model, stored as a policy");
    optimize_cmd->add_option("--defender", rspace.defender, "Optimise against random or optimal")
        ->check(CLI::IsMember({"random", "optimal"}))
        ->capture_default_str();
    optimize_cmd->add_option("--name", rspace.name, "Policy name (default best-<defender>)");
    optimize_cmd
        ->add_option("--max-iterations", rspace.max_iterations, "Policy-iteration rounds at most")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    add_db(optimize_cmd, rspace.db);
    optimize_cmd->add_flag("--json", rspace.json, "One JSON object on stdout");
    optimize_cmd->add_flag("--quiet", rspace.quiet, "No progress on stderr");
    optimize_cmd->callback([&rspace] { rspace.optimize = true; });

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return usage_error(app, e);
    }

    try {
        if (*perft_cmd) return rookie::run_perft(perft);
        if (*bench_cmd) {
            bench.stockfish = !no_stockfish;
            return rookie::run_bench(bench);
        }
        if (*demo_cmd) return rookie::run_demo();
        if (*tb_cmd) return rookie::run_tablebase(tablebase);
        if (*eval_cmd) return rookie::run_eval(eval);
        if (*explain_cmd) {
            if (explain.fen.empty() && !explain.list) {
                fmt::print(
                    stderr,
                    "rookie explain: a FEN or --list is required (see 'rookie explain --help')\n");
                return code(ExitCode::Usage);
            }
            return rookie::run_explain(explain);
        }
        if (*rspace_cmd) return rookie::run_rspace(rspace);
        if (*train_cmd) {
            // Options of one domain given to another are a mistake, not a silent no-op.
            const std::pair<const char*, const char*> only[] = {
                {"--defender", "krk"}, {"--size", "grid"}, {"--variant", "taxi"}};
            for (const auto& [option, domain] : only)
                if (train_cmd->count(option) && train.domain != domain) {
                    fmt::print(stderr, "rookie train: {} applies to --domain {}\n", option, domain);
                    return rookie::code(rookie::ExitCode::Usage);
                }
            for (const char* option : {"--defender", "--size", "--variant", "--baseline"})
                train.environment_given |= train_cmd->count(option) > 0;
            return rookie::run_train(train);
        }
        if (*report_cmd) return rookie::run_report(report);
        if (*uci_cmd) return rookie::run_uci();
        if (*play_cmd) return rookie::run_play(play);
        if (*policies_cmd) return rookie::run_policies(policies);
    } catch (const rookie::store::StoreError& e) {
        // A database refused or failing: a data or I/O error.
        fmt::print(stderr, "rookie: {}\n", e.what());
        return code(ExitCode::Data);
    } catch (const std::exception& e) {
        fmt::print(stderr, "rookie: {}\n", e.what());
        return code(ExitCode::Failure);
    }

    fmt::print(stderr, "rookie: a subcommand is required (see 'rookie --help')\n");
    return code(ExitCode::Usage);
}
