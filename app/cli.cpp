// The `rookie` command line. CLI11 is confined to this translation unit (it compiles slowly);
// each subcommand is declared by one add_* function below, and runs one of app/commands.hpp.
// Domain, defender and strategy names come from their registries (experiments/).

#include "app/cli.hpp"

#include <functional>
#include <set>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "experiments/ladder.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/strategies.hpp"
#include "learner/model_learning.hpp"
#include "play/version.hpp"
#include "store/database.hpp"

namespace rookie {

namespace {

// CLI11's messages, reduced to the one line rookie promises on stderr.
int usage_error(const CLI::App& app, const CLI::Error& e) {
    std::string where = app.get_name();
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    fmt::print(stderr, "{}: {} (see '{} --help')\n", app.get_name(), e.what(), where);
    return code(ExitCode::Usage);
}

// A declared subcommand and what runs it once parsed.
struct Command {
    CLI::App* cli = nullptr;
    std::function<int()> run;
};

void add_db(CLI::App* cmd, std::optional<std::string>& db) {
    cmd->add_option("--db", db, "Database file (default: $ROOKIE_DB, else rookie.db)");
}

void add_domain(CLI::App* cmd, std::string& domain, const std::string& help) {
    cmd->add_option("--domain", domain, help)
        ->check(CLI::IsMember(domain_names()))
        ->capture_default_str();
}

std::vector<std::string> strategy_names() {
    std::vector<std::string> out;
    for (const auto& s : strategies()) out.emplace_back(s.name);
    return out;
}

std::string strategy_help() {
    std::string help = "White's strategy:";
    for (const auto& s : strategies()) help += fmt::format(" {} ({});", s.name, s.description);
    return help;
}

// "krk 5000, grid 100, taxi 500": a training default of every domain, for help texts.
std::string per_domain(const std::function<std::string(const DomainSpec&)>& value) {
    std::string out;
    for (const auto& d : domains())
        out += fmt::format("{}{} {}", out.empty() ? "" : ", ", d.name, value(d));
    return out;
}

// The environment options (--defender, --size, --variant, --baseline) given on the command
// line, as flags: the commands refuse those that do not apply to their domain.
std::vector<std::string> given_options(const CLI::App* cmd, bool with_defender) {
    std::vector<std::string> out;
    for (const char* flag : {"--defender", "--size", "--variant", "--baseline"})
        if ((with_defender || std::string_view(flag) != "--defender") &&
            cmd->get_option_no_throw(flag) && cmd->count(flag) > 0)
            out.emplace_back(flag);
    return out;
}

Command add_perft(CLI::App& app, PerftOptions& o) {
    auto* cmd = app.add_subcommand(
        "perft", "Count leaf nodes of the legal move tree (Stockfish-compatible)");
    cmd->add_option("fen", o.fen, "Position in FEN (either side may own the rook)")->required();
    cmd->add_option("depth", o.depth, "Depth in plies")->required()->check(CLI::Range(0, 20));
    cmd->add_flag("--divide", o.divide, "Print the count below each root move");
    return {cmd, [&o] { return run_perft(o); }};
}

Command add_bench(CLI::App& app, BenchOptions& o, bool& no_stockfish) {
    auto* cmd = app.add_subcommand("bench", "Speed figures, one line each");
    cmd->add_option("what", o.what,
                    "Which benchmark: perft, tablebase, relations, train, serve or all")
        ->check(CLI::IsMember({"perft", "tablebase", "relations", "train", "serve", "all"}))
        ->capture_default_str();
    cmd->add_option("--depth", o.perft_depth, "Perft depth")
        ->check(CLI::Range(1, 10))
        ->capture_default_str();
    cmd->add_option("--repeat", o.repeat, "Runs per measurement (the median is shown)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_flag("--no-stockfish", no_stockfish, "Do not time Stockfish beside rookie");
    cmd->add_flag("--json", o.json, "One JSON document on stdout");
    return {cmd, [&o, &no_stockfish] {
                o.stockfish = !no_stockfish;
                return run_bench(o);
            }};
}

Command add_tablebase(CLI::App& app, TablebaseOptions& o) {
    auto* cmd =
        app.add_subcommand("tablebase", "Build, probe, verify and describe the KRK tablebase");
    cmd->require_subcommand(1);
    auto* build = cmd->add_subcommand("build", "Solve KRK by retrograde analysis and store it");
    auto* probe = cmd->add_subcommand(
        "probe", "Value and best moves of positions (FEN arguments, or one FEN per line on stdin)");
    auto* verify = cmd->add_subcommand(
        "verify", "Check the tablebase: Bellman consistency, optionally Gaviota and krkopt");
    auto* stats =
        cmd->add_subcommand("stats", "Counts and DTM histograms beside docs/reference.md");
    for (CLI::App* sub : {build, probe, verify, stats}) {
        add_db(sub, o.db);
        sub->add_flag("--json", o.json, "JSON on stdout");
        sub->add_flag("--quiet", o.quiet, "No notes on stderr");
        sub->add_option("--size", o.size,
                        "The n x n board, 3..16 (8: the 8x8 table, its own storage and view)")
            ->check(CLI::Range(3, 16))
            ->capture_default_str();
        sub->callback([sub, &o] { o.action = sub->get_name(); });
    }
    probe->add_option("fen", o.fens, "Positions in FEN (default: read stdin)");
    verify->add_option("--gaviota", o.gaviota,
                       "Also compare every position with the Gaviota tables in this directory "
                       "(e.g. /usr/share/gaviotatb/gtb4)");
    verify->add_option("--krkopt", o.krkopt,
                       "Also check the UCI krkopt data set row by row (e.g. "
                       "tests/data/krkopt.data)");
    return {cmd, [&o] { return run_tablebase(o); }};
}

void add_shield(CLI::App* cmd, std::optional<std::string>& shield) {
    cmd->add_option(
           "--shield", shield,
           "With --strategy learned: progress (the default: every move brings the "
           "hand-made proof's bound down, so no defender can hold it), budget ("
           "the same within a budget of moves that falls each move; one number of memory) or "
           "none (the bare greedy policy)")
        ->check(CLI::IsMember(shield_names()));
}

void add_eval_krk_options(CLI::App* cmd, EvalOptions& o, bool& exact_flag) {
    cmd->add_option("--strategy", o.strategy, strategy_help())
        ->check(CLI::IsMember(strategy_names()))
        ->capture_default_str();
    cmd->add_option("--defender", o.defender,
                    "Black: random (uniform over legal moves), optimal (exact: maximises this "
                    "strategy's expected moves; played: the tablebase's longest resistance) or "
                    "policy:NAME (a stored learned defender, exact only: the starts it holds "
                    "beside the optimal defender's)")
        ->capture_default_str();
    CLI::Option* exact =
        cmd->add_flag("--exact", exact_flag, "Exact over all starts (the default)");
    auto* positions =
        cmd->add_option("--positions", o.positions, "Random starts of the paper's protocol")
            ->check(CLI::Range(1, 10'000'000));
    exact->excludes(positions);
    cmd->add_option("--repeat", o.repeat, "Games per start in the paper's protocol")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cmd->add_option("--pgn", o.pgn, "With --positions: write every game to this PGN file");
    add_shield(cmd, o.shield);
}

Command add_eval(CLI::App& app, EvalOptions& o, bool& exact) {
    auto* cmd = app.add_subcommand(
        "eval",
        "Evaluate a strategy: exactly over all 175,168 starts (default), or by the paper's "
        "protocol of played games (--positions N --repeat R --seed S); with --domain grid or "
        "taxi, a learned policy's greedy steps against the optimum");
    add_domain(cmd, o.domain, "krk, or grid or taxi (a policy learned there)");
    cmd->add_option("--size", o.environment.size,
                    "krk: play on the n x n board, N or NxN, 3..16 (default 8), exactly over its "
                    "starts or by the protocol (--positions); grid: play on this WxH grid "
                    "(default the one it learned on)");
    cmd->add_option("--variant", o.environment.variant,
                    "taxi: play on this variant: classic, augmented or modified (default the "
                    "one it learned on)");
    cmd->add_option("--paths", o.paths, "grid, taxi: also show N greedy episodes")
        ->check(CLI::Range(0, 1000));
    add_eval_krk_options(cmd, o, exact);
    cmd->add_option("--seed", o.seed, "Seed of the starts and of every random choice")
        ->capture_default_str();
    cmd->add_option("--policy", o.policy,
                    "With --strategy learned, or --domain grid|taxi: the policy (default the "
                    "domain's newest)");
    add_db(cmd, o.db);
    cmd->add_flag("--json", o.json, "One JSON object on stdout");
    cmd->add_flag("--quiet", o.quiet, "No notes on stderr");
    return {cmd, [&o, cmd] {
                o.given = given_options(cmd, false);
                return run_eval(o);
            }};
}

void add_train_settings(CLI::App* cmd, TrainOptions& o) {
    cmd->add_option("--alpha", o.alpha, "Step size of the constant schedule")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--alpha-schedule", o.schedule,
                    "visits: max(alpha-min, 1/n) with n the pair's visits (krk's default); "
                    "constant: --alpha throughout (the paper; grid's and taxi's default)")
        ->check(CLI::IsMember(learn::schedule_names()));
    cmd->add_option("--alpha-min", o.alpha_min, "Floor of the visits schedule")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--gamma", o.gamma, "Discount (default: " + per_domain([](const DomainSpec& d) {
                                            return fmt::format("{}", d.train.gamma);
                                        }) + ")")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--epsilon", o.epsilon,
                    fmt::format("Exploration rate (default: {} with --method model, else 0.1)",
                                learn::ModelEpsilon))
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--lambda", o.lambda, "Trace decay of Q(lambda)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--method", o.method,
                    "qlambda: Watkins's Q(lambda); q: one-step rQ-learning exactly as the "
                    "paper's Table 1; model: certainty equivalence over the recorded r-space "
                    "transitions (default: " +
                        per_domain([](const DomainSpec& d) {
                            return std::string(learn::to_string(d.train.method));
                        }) +
                        "; the flat baseline's: q)")
        ->check(CLI::IsMember(learn::method_names()));
    cmd->add_option("--prior", o.prior,
                    "The order ties and unvisited r-states follow: handmade (the r-actions' own "
                    "order, the hand-made strategy's for krk) or shuffled (a random order fixed "
                    "by the seed)")
        ->check(CLI::IsMember(prior_names()))
        ->capture_default_str();
    cmd->add_flag("--one-step", o.one_step, "The same as --method q");
    cmd->add_option("--q0", o.q0, "Initial Q of every pair")->capture_default_str();
}

Command add_train(CLI::App& app, TrainOptions& o, std::string& baseline) {
    auto* cmd = app.add_subcommand(
        "train",
        "Self-play learning over the r-space (krk: model-based by default; grid, taxi: "
        "Q(lambda)), stored as a policy");
    add_domain(cmd, o.domain,
               "Learning domain: krk, grid (the paper's section 4) or taxi (section 4.1)");
    cmd->add_option("--episodes,--games", o.episodes,
                    "Episodes to train up to (default: " + per_domain([](const DomainSpec& d) {
                        return std::to_string(d.train.episodes);
                    }) + ")")
        ->check(CLI::Range(1L, 1'000'000'000L));
    cmd->add_option("--seed", o.seed, "Seed of every random choice")->capture_default_str();
    cmd->add_option("--name", o.name,
                    "Policy name (default <domain>-<defender, size or variant>[-flat]-s<seed>)");
    cmd->add_option("--experiment", o.experiment,
                    "The experiment the runs belong to, as the report groups them (default: "
                    "with --runs R, the name; else the name without a trailing -s<seed> or "
                    "-<number>)");
    cmd->add_option("--defender", o.environment.defender,
                    "krk: black random (the paper, the default) or optimal")
        ->check(CLI::IsMember(defender_names()));
    cmd->add_option("--size", o.environment.size,
                    "krk: learn on the n x n board, N or NxN, 3..16 (default 8); grid: the "
                    "grid's size WxH (default 5x5)");
    cmd->add_option("--variant", o.environment.variant,
                    "taxi: classic (Taxi-v3, the default), augmented (a row on top) or "
                    "modified (augmented, two more walls, a fifth rank)");
    cmd->add_option("--baseline", baseline,
                    "grid, taxi: flat = ordinary one-step Q-learning over the primitive states "
                    "and actions, the baseline")
        ->check(CLI::IsMember({"none", "flat"}))
        ->capture_default_str();
    cmd->add_flag("--self-play", o.self_play,
                  "krk: a defender learns in the same games (rQ-learning over black's own "
                  "relations); stores white as --name and the defender as NAME-black");
    add_train_settings(cmd, o);
    return {cmd, [&o, &baseline, cmd] {
                o.environment.flat = baseline == "flat";
                o.given = given_options(cmd, true);
                return o.self_play ? run_train_self_play(o) : run_train(o);
            }};
}

void add_train_run_options(CLI::App* cmd, TrainOptions& o) {
    cmd->add_option("--runs", o.runs, "Independent runs (seeds S, S+1, ...), in parallel")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    cmd->add_option("--checkpoint-every", o.checkpoint_every, "Episodes between checkpoints")
        ->check(CLI::Range(1L, 1'000'000'000L))
        ->capture_default_str();
    cmd->add_option(
           "--curve-every", o.curve_every,
           "Episodes per learning-curve point (default: " + per_domain([](const DomainSpec& d) {
               return std::to_string(d.train.curve_every);
           }) + ")")
        ->check(CLI::Range(1L, 1'000'000'000L));
    add_db(cmd, o.db);
    cmd->add_flag("--resume", o.resume, "Continue the named policy from its last checkpoint");
    cmd->add_flag("--json", o.json, "One JSON document on stdout");
    cmd->add_flag("--no-progress", o.no_progress, "No progress on stderr");
    cmd->add_flag("--quiet", o.quiet, "No notes or progress on stderr");
}

Command add_report(CLI::App& app, ReportOptions& o) {
    auto* cmd = app.add_subcommand(
        "report",
        "The comparison report: Markdown with SVG plots and CSV files (tablebase, every strategy "
        "exactly, learning curves, the r-space, the deep-RL baseline, grid and taxi)");
    cmd->add_option("--out", o.out, "Directory to write report.md and its files to")
        ->capture_default_str();
    cmd->add_option("--db", o.dbs,
                    "Database file; repeat it to merge the runs of several (default: $ROOKIE_DB, "
                    "else rookie.db)");
    cmd->add_option("--db-dir", o.db_dir,
                    "Also merge every *.db file in this directory (rookie sweep's runs)");
    cmd->add_option("--policy", o.policies,
                    "KRK policies to include (repeatable; default every stored one)");
    cmd->add_option("--strategy", o.strategies,
                    "Built-in strategies to include: random, tablebase, expectimax (repeatable; "
                    "default all; the hand-made one is always there)")
        ->check(CLI::IsMember({"random", "manual", "tablebase", "expectimax"}));
    cmd->add_option("--seed", o.seed, "Seed of the protocol games and example paths")
        ->capture_default_str();
    cmd->add_option("--sizes", o.sizes,
                    "KRK boards of the board-sizes section, A-B or A,B,C from 3 to 16 (default "
                    "4-10; the section appears when a policy learned on another board than 8x8 "
                    "is stored, or with this option)");
    cmd->add_flag("--quiet", o.quiet, "No progress on stderr");
    return {cmd, [&o] { return run_report(o); }};
}

Command add_sweep(CLI::App& app, SweepOptions& o) {
    auto* cmd = app.add_subcommand(
        "sweep",
        "A grid of training runs (methods x priors x --param values x seeds), each an "
        "independent `rookie train` writing its own database in --db-dir");
    add_domain(cmd, o.domain, "Learning domain");
    cmd->add_option("--method", o.methods,
                    "Methods, comma-separated or repeated: qlambda, q, model (default: the "
                    "domain's)")
        ->delimiter(',')
        ->check(CLI::IsMember(learn::method_names()));
    cmd->add_option("--prior", o.priors, "Priors, comma-separated: handmade, shuffled")
        ->delimiter(',')
        ->check(CLI::IsMember(prior_names()))
        ->capture_default_str();
    cmd->add_option("--param", o.params,
                    "A train option's values, NAME=V1,V2,... (repeatable; NAME: epsilon, gamma, "
                    "lambda, alpha, alpha-min, q0)");
    cmd->add_option("--seeds", o.seeds, "Seeds: A-B or A,B,C")->capture_default_str();
    cmd->add_option("--episodes,--games", o.episodes,
                    "Episodes of every run (default: the domain's)")
        ->check(CLI::Range(1L, 1'000'000'000L));
    cmd->add_option("--checkpoint-every", o.checkpoint_every,
                    "Episodes between checkpoints (each one an exact evaluation; default train's)")
        ->check(CLI::Range(1L, 1'000'000'000L));
    cmd->add_option("--curve-every", o.curve_every,
                    "Episodes per learning-curve point (KRK evaluates at the first point after "
                    "each checkpoint; default train's)")
        ->check(CLI::Range(1L, 1'000'000'000L));
    cmd->add_option("--defender", o.defender, "krk: the defender every run learns against")
        ->check(CLI::IsMember(defender_names()));
    cmd->add_option("--size", o.size, "grid: the size every run learns on");
    cmd->add_option("--variant", o.variant, "taxi: the variant every run learns on");
    cmd->add_option("--baseline", o.baseline, "grid, taxi: flat")
        ->check(CLI::IsMember({"none", "flat"}));
    cmd->add_option("--db-dir", o.db_dir, "Directory of the runs' databases (and logs)")
        ->capture_default_str();
    cmd->add_option("-j,--jobs", o.jobs, "Runs at a time")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    cmd->add_flag(
        "--print-jobs", o.print_jobs,
        "Print one command line per run (for GNU parallel or a Slurm array) and run none");
    cmd->add_flag("--quiet", o.quiet, "Only failures on stderr");
    auto* ladder = cmd->add_flag("--ladder", o.ladder,
                                 "krk: the ablation ladder instead (positions x moves, positions x "
                                 "r-actions, r-states x r-actions; docs/learner.md), in-process "
                                 "into DIR/ladder.db (default --episodes 100000)");
    cmd->add_option("--rungs", o.rungs,
                    "With --ladder: the rungs to run, comma-separated (default all): "
                    "position-moves, position-ractions, rstate-ractions, rstate-full")
        ->delimiter(',')
        ->check(CLI::IsMember(ladder_rung_keys()))
        ->needs(ladder);
    const std::set<std::string> its{"--ladder", "--rungs", "--seeds", "--episodes",
                                    "--db-dir", "--jobs",  "--quiet", "--help"};
    for (CLI::Option* option : cmd->get_options())
        if (!its.count(option->get_name())) ladder->excludes(option);
    return {cmd, [&o] { return run_sweep(o); }};
}

Command add_policies(CLI::App& app, PoliciesOptions& o) {
    auto* cmd = app.add_subcommand("policies", "The stored policies");
    add_db(cmd, o.db);
    cmd->add_flag("--json", o.json, "JSON on stdout");
    return {cmd, [&o] { return run_policies(o); }};
}

Command add_serve(CLI::App& app, ServeOptions& o) {
    auto* cmd = app.add_subcommand(
        "serve", "HTTP server: the Lichess tablebase API, explain, engine moves (docs/serve.md)");
    cmd->add_option("--host", o.host, "Address to listen on (another than localhost exposes it)")
        ->capture_default_str();
    cmd->add_option("--port", o.port, "Port (0: any free one, printed)")
        ->check(CLI::Range(0, 65535))
        ->capture_default_str();
    cmd->add_option("--threads", o.threads,
                    "Server threads: one per kept-alive connection, so at least the clients")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    add_db(cmd, o.db);
    cmd->add_option("--static", o.static_dir,
                    "Directory of the page's files (default: the repository's serve/static)");
    cmd->add_flag("--quiet", o.quiet, "Say nothing on stderr about tables built in memory");
    return {cmd, [&o] { return run_serve(o); }};
}

Command add_play(CLI::App& app, PlayOptions& o) {
    auto* cmd =
        app.add_subcommand("play", "Play KRK against rookie in the console (or through a pipe)");
    cmd->add_option("--as", o.as, "white: attack against perfect defence; black: defend")
        ->check(CLI::IsMember({"white", "black"}))
        ->capture_default_str();
    cmd->add_option("--strategy", o.strategy, "rookie's strategy when it attacks")
        ->check(CLI::IsMember(strategy_names()))
        ->capture_default_str();
    cmd->add_option("--policy", o.policy,
                    "With --strategy learned: the policy (default the newest)");
    cmd->add_option("--defender", o.defender,
                    "With --as white, rookie's defence: tablebase (perfect) or policy:NAME (a "
                    "stored learned defender)")
        ->capture_default_str();
    add_shield(cmd, o.shield);
    cmd->add_option("--size", o.size,
                    "The n x n board, 3..16 (default: the --fen's board, else 8); a FEN given "
                    "with it must be of that size")
        ->check(CLI::Range(3, 16));
    cmd->add_option("--fen", o.fen, "Start position (default: a random one)");
    cmd->add_option("--seed", o.seed, "Seed of random starts and choices")->capture_default_str();
    cmd->add_flag("--ascii", o.ascii, "Draw the board with letters instead of Unicode pieces");
    add_db(cmd, o.db);
    return {cmd, [&o] { return run_play(o); }};
}

Command add_explain(CLI::App& app, ExplainOptions& o) {
    auto* cmd = app.add_subcommand(
        "explain", "The relations, r-state and r-actions of a position, with each move's DTM");
    cmd->add_option("fen", o.fen, "Position in FEN, the rook's side to move");
    cmd->add_flag("--list", o.list, "List the relations and r-actions instead");
    add_domain(cmd, o.domain, "Whose relations and r-actions: krk, grid or taxi (with --list)");
    cmd->add_flag("--markdown", o.markdown, "With --list: the Markdown of docs/relations.md");
    cmd->add_option("--size", o.size, "The FEN's n x n board, 3..16 (default 8)")
        ->check(CLI::Range(3, 16))
        ->capture_default_str();
    add_db(cmd, o.db);
    cmd->add_flag("--json", o.json, "One JSON object on stdout");
    cmd->add_flag("--quiet", o.quiet, "No notes on stderr");
    return {cmd, [&o] {
                if (o.fen.empty() && !o.list) {
                    fmt::print(stderr,
                               "rookie explain: a FEN or --list is required (see "
                               "'rookie explain --help')\n");
                    return code(ExitCode::Usage);
                }
                return run_explain(o);
            }};
}

// --size on rspace and its subcommands.
void add_rspace_size(CLI::App* on, RSpaceOptions& o) {
    on->add_option("--size", o.size, "The n x n board, 3..16 (8: the 8x8 board's tables)")
        ->check(CLI::Range(3, 16))
        ->capture_default_str();
}

// `rookie rspace optimize`.
void add_rspace_optimize(CLI::App* parent, RSpaceOptions& o) {
    auto* optimize = parent->add_subcommand(
        "optimize",
        "The best r-space policy by policy iteration over the exact model, stored as a policy");
    optimize->add_option("--defender", o.defender, "Optimise against random or optimal")
        ->check(CLI::IsMember(defender_names()))
        ->capture_default_str();
    add_rspace_size(optimize, o);
    optimize->add_option("--name", o.name, "Policy name (default best-<defender>)");
    optimize->add_flag("--force", o.force, "Replace a stored policy of that name");
    optimize
        ->add_option("--max-iterations", o.max_iterations,
                     "Policy-iteration rounds at most, per start")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    optimize->add_option("--from", o.from,
                         "Also start from this stored KRK policy's r-space choices (repeatable)");
    optimize
        ->add_option("--random-starts", o.random_starts,
                     "Also start from N uniformly random r-space policies")
        ->check(CLI::Range(0, 100))
        ->capture_default_str();
    optimize->add_option("--seed", o.seed, "Seed of the first random start (then seed+1, ...)")
        ->capture_default_str();
    add_db(optimize, o.db);
    optimize->add_flag("--json", o.json, "One JSON object on stdout");
    optimize->add_flag("--quiet", o.quiet, "No progress on stderr");
    optimize->callback([&o] { o.optimize = true; });
}

// `rookie rspace diagnose`.
void add_rspace_diagnose(CLI::App* parent, RSpaceOptions& o) {
    auto* diagnose = parent->add_subcommand(
        "diagnose",
        "Where a policy over the r-space loses against the optimum, r-state by r-state, and how "
        "much of it is aliasing");
    add_rspace_size(diagnose, o);
    diagnose->add_option("--policy", o.policy,
                         "A stored KRK policy, or manual (default: the best r-space policy found "
                         "afresh from the hand-made start)");
    diagnose->add_option("--top", o.top, "The costliest r-states listed")
        ->check(CLI::Range(0, 100000))
        ->capture_default_str();
    diagnose->add_option("--pictures", o.pictures, "The most aliased r-states drawn, 0..20")
        ->check(CLI::Range(0, 20))
        ->capture_default_str();
    diagnose->add_option("--out", o.out,
                         "Write the pictures there as SVG (aliased-K-rstate-S.svg)");
    auto* estimate =
        diagnose
            ->add_option("--estimate", o.estimate,
                         "Also estimate the aliasing from the default learner's first N games "
                         "(seed --seed), beside the exact figures")
            ->check(CLI::Range(0L, 10'000'000L))
            ->capture_default_str();
    diagnose->add_option("--seed", o.seed, "The estimate's learner's seed")
        ->needs(estimate)
        ->capture_default_str();
    add_db(diagnose, o.db);
    diagnose->add_flag("--json", o.json, "One JSON object on stdout, every r-state in it");
    diagnose->add_flag("--quiet", o.quiet, "No word of a tablebase built in memory");
    diagnose->callback([&o] { o.diagnose = true; });
}

// `rookie rspace ablate`.
void add_rspace_ablate(CLI::App* parent, RSpaceOptions& o) {
    auto* ablate = parent->add_subcommand(
        "ablate",
        "Each relation and r-action left out in turn: the best r-space policy found and the "
        "default learner, exactly, and the smallest set of relations found");
    ablate->add_option("--seeds", o.ablate_seeds, "The learner's seeds, A-B or A,B,C")
        ->capture_default_str();
    ablate->add_option("--games", o.ablate_games, "Game counts evaluated, ascending")
        ->capture_default_str();
    auto* only =
        ablate->add_option("--only", o.ablate_only, "Leave out only relations or only r-actions")
            ->check(CLI::IsMember({"relations", "ractions"}));
    ablate
        ->add_option("--parts", o.ablate_parts,
                     "Leave out only these relations and r-actions, in turn (comma-separated)")
        ->delimiter(',')
        ->excludes(only);
    ablate->add_flag("--no-smallest", o.no_smallest, "Skip the search for the smallest set");
    ablate
        ->add_option("--max-iterations", o.max_iterations,
                     "Policy-iteration rounds at most, per variant")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    ablate
        ->add_option("--tolerance", o.tolerance,
                     "The smallest set stays within this many moves of the full set's best found")
        ->check(CLI::Range(0.0, 100.0))
        ->capture_default_str();
    ablate->add_option("--threads", o.threads, "Variants side by side (0: one per core)")
        ->check(CLI::Range(0u, 64u))
        ->capture_default_str();
    add_db(ablate, o.db);
    ablate->add_flag("--json", o.json, "One JSON object on stdout");
    ablate->add_flag("--quiet", o.quiet, "No progress on stderr");
    ablate->callback([&o] { o.ablate = true; });
}

// `rookie rspace refine`.
void add_rspace_refine(CLI::App* parent, RSpaceOptions& o) {
    auto* refine = parent->add_subcommand(
        "refine",
        "The learner that splits r-states by pool predicates as it plays, beside the hand-made "
        "r-space, exact over seeds");
    refine->add_option("--seeds", o.ablate_seeds, "The learner's seeds, A-B or A,B,C")
        ->capture_default_str();
    refine->add_option("--games", o.ablate_games, "Game counts evaluated, ascending")
        ->capture_default_str();
    refine->add_option("--block", o.block, "Games between two rounds of splits")
        ->check(CLI::Range(1L, 10'000'000L))
        ->capture_default_str();
    refine
        ->add_option("--threshold", o.split_threshold,
                     "Estimated white moves per game a split must save")
        ->check(CLI::Range(0.0, 100.0))
        ->capture_default_str();
    refine->add_option("--max-splits", o.max_splits, "Splits a round at most")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    refine->add_flag("--best-found", o.best_found,
                     "Also the best policy found over each refined r-space (policy iteration)");
    refine->add_option("--threads", o.threads, "Runs side by side (0: one per core)")
        ->check(CLI::Range(0u, 64u))
        ->capture_default_str();
    add_db(refine, o.db);
    refine->add_flag("--json", o.json, "One JSON object on stdout");
    refine->add_flag("--quiet", o.quiet, "No word of a tablebase built in memory");
    refine->callback([&o] { o.refine = true; });
}

// `rookie rspace scratch`.
void add_rspace_scratch(CLI::App* parent, RSpaceOptions& o) {
    auto* scratch = parent->add_subcommand(
        "scratch",
        "The representation learned from the candidate pool alone (no hand-made relation, "
        "r-action or order), exact over seeds");
    add_rspace_size(scratch, o);
    scratch->add_option("--play-on", o.play_on, "Other boards the final policies play on, 3..16")
        ->check(CLI::Range(3, 16))
        ->delimiter(',');
    scratch->add_option("--seeds", o.ablate_seeds, "The learner's seeds, A-B or A,B,C")
        ->capture_default_str();
    scratch->add_option("--games", o.ablate_games, "Game counts evaluated, ascending")
        ->capture_default_str();
    scratch->add_option("--block", o.scratch_block, "Games between two rounds of splits")
        ->check(CLI::Range(1L, 10'000'000L))
        ->capture_default_str();
    scratch->add_option("--max-splits", o.scratch_max_splits, "Splits a round at most")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    scratch->add_option("--epsilon", o.epsilon, "The learner's exploration rate")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    scratch->add_option("--name", o.name,
                        "Store the first seed's final policy under this name (eval, play and "
                        "uci play it as --strategy scratch)");
    scratch->add_flag("--force", o.force, "Replace a stored scratch policy of that name");
    scratch->add_option("--threads", o.threads, "Runs side by side (0: one per core)")
        ->check(CLI::Range(0u, 64u))
        ->capture_default_str();
    add_db(scratch, o.db);
    scratch->add_flag("--json", o.json, "One JSON object on stdout");
    scratch->add_flag("--quiet", o.quiet, "No word of a tablebase built in memory");
    scratch->callback([&o] { o.scratch = true; });
}

// `rookie rspace front`.
void add_rspace_front(CLI::App* parent, RSpaceOptions& o) {
    auto* front = parent->add_subcommand(
        "front",
        "The front of r-space policies no defender holds, against both defenders, "
        "with learned policies and stochastic ones beside it");
    RSpaceFrontOptions& f = o.front_options;
    add_rspace_size(front, o);
    const auto list = [&](const char* name, auto& values, const char* what) {
        return front->add_option(name, values, what)->delimiter(',')->capture_default_str();
    };
    list("--weights", f.weights, "The optimal defender's weights in the objective, in turn")
        ->check(CLI::Range(0.0, 1.0));
    front->add_option("--from", f.from, "Also start from this stored policy (repeatable)");
    front->add_option("--random-starts", f.random_starts, "Also start from N random policies")
        ->check(CLI::Range(0, 100))
        ->capture_default_str();
    front->add_option("--seed", f.seed, "The first random start's seed")->capture_default_str();
    front->add_option("--max-iterations", f.max_iterations, "Iterations per start and weight")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    front->add_option("--patience", f.patience, "Single switches tried after one fails")
        ->check(CLI::Range(0, 1000))
        ->capture_default_str();
    front->add_option("--learned", f.learned, "A stored policy placed beside it (repeatable)");
    list("--temperatures", f.temperatures, "Their Boltzmann distributions' temperatures")
        ->check(CLI::PositiveNumber);
    list("--mixtures", f.mixtures, "Their mixtures' shares of the robust optimum")
        ->check(CLI::Range(0.0, 1.0));
    front->add_option("--plot", o.plot, "Write the plot (SVG) to this file");
    front->add_option("--threads", o.threads, "Starts side by side (0: one per core)")
        ->check(CLI::Range(0u, 64u))
        ->capture_default_str();
    add_db(front, o.db);
    front->add_flag("--json", o.json, "One JSON object on stdout");
    front->add_flag("--quiet", o.quiet, "No progress on stderr");
    front->callback([&o] { o.front = true; });
}

Command add_rspace(CLI::App& app, RSpaceOptions& o) {
    auto* cmd = app.add_subcommand(
        "rspace", "Size of the r-space over all positions and where well-definedness fails");
    cmd->add_flag("--json", o.json, "One JSON object on stdout");
    add_rspace_size(cmd, o);
    add_rspace_optimize(cmd, o);
    add_rspace_diagnose(cmd, o);
    add_rspace_ablate(cmd, o);
    add_rspace_refine(cmd, o);
    add_rspace_scratch(cmd, o);
    add_rspace_front(cmd, o);
    return {cmd, [&o] { return run_rspace(o); }};
}

Command add_selfplay(CLI::App& app, SelfPlayCliOptions& o) {
    auto* cmd = app.add_subcommand(
        "selfplay",
        "Self-play: white's rQ-learner and a defender that learns, in the same games, exact "
        "over seeds against the random, the optimal and the learned defender");
    const auto option = [cmd](const char* name, auto& value, const std::string& help) {
        return cmd->add_option(name, value, help)->capture_default_str();
    };
    option("--size", o.size, "The n x n board, 3..16")->check(CLI::Range(3, 16));
    option("--seeds", o.seeds, "The runs' seeds, A-B or A,B,C");
    option("--games", o.games, "Game counts evaluated, ascending (every game of the schedule)");
    option("--schedule", o.schedule,
           "repair: both learn --white-games games, then in rounds of --block games the "
           "planning defender plays white frozen and each cycle sends a learned r-state back to "
           "the hand-made order; simultaneous: both learn in every game; defender: white learns "
           "--white-games games against the random king, then the defender against it frozen; "
           "alternating: blocks of --block games, each side in turn")
        ->check(CLI::IsMember({"repair", "simultaneous", "defender", "alternating"}));
    option("--white-games", o.white_games, "repair, defender: the games before the second phase");
    option("--block", o.block, "repair, alternating: the games of a round (a side's block)");
    option("--method", o.method, "White's learner: model, qlambda or q")
        ->check(CLI::IsMember(learn::method_names()));
    option("--view", o.view,
           "The defender's view: relations (its 10 relations, r-actions as what holds after its "
           "move) or positions (a value per position: tabular)")
        ->check(CLI::IsMember({"relations", "positions"}));
    option("--draw-cost", o.draw_cost,
           "> 0: white's rewards are costs, -1 a move and -COST more for a draw (0: the paper's "
           "+1 for mate, -1 for a draw)");
    cmd->add_option("--gamma", o.gamma, "White's discount (default: the learner's)");
    option("--black-alpha", o.black_alpha, "The defender's step size");
    option("--black-epsilon", o.black_epsilon, "The defender's exploration rate");
    option("--threads", o.threads, "Runs side by side (0: one per core)");
    cmd->add_option("--name", o.name,
                    "Store the first seed's pair: white as NAME (eval --strategy learned "
                    "--policy NAME), the defender as NAME-black (eval --defender "
                    "policy:NAME-black)");
    cmd->add_flag("--force", o.force, "Replace stored policies of those names");
    add_db(cmd, o.db);
    cmd->add_flag("--json", o.json, "One JSON object on stdout");
    cmd->add_flag("--quiet", o.quiet, "No word of a tablebase built in memory");
    return {cmd, [&o] { return run_selfplay(o); }};
}

// Every option struct the subcommands fill.
struct Options {
    PerftOptions perft;
    BenchOptions bench;
    bool no_stockfish = false;
    TablebaseOptions tablebase;
    EvalOptions eval;
    bool exact = false;  // --exact: the default made explicit
    TrainOptions train;
    std::string baseline = "none";
    ReportOptions report;
    PoliciesOptions policies;
    SweepOptions sweep;
    PlayOptions play;
    ExplainOptions explain;
    RSpaceOptions rspace;
    SelfPlayCliOptions selfplay;
    DemoOptions demo;
    ServeOptions serve;
};

std::vector<Command> add_commands(CLI::App& app, Options& o) {
    std::vector<Command> all;
    all.push_back(add_perft(app, o.perft));
    all.push_back(add_bench(app, o.bench, o.no_stockfish));
    {
        CLI::App* demo =
            app.add_subcommand("demo", "The paper's experiments end to end (the main job)");
        demo->add_flag("--deep", o.demo.deep,
                       "Also the deep-RL baseline: 5 DQN runs of 1,000 games through the Python "
                       "module (about 3 more minutes)");
        all.push_back({demo, [&o] { return run_demo(o.demo); }});
    }
    all.push_back(add_tablebase(app, o.tablebase));
    all.push_back(add_eval(app, o.eval, o.exact));
    Command train = add_train(app, o.train, o.baseline);
    add_train_run_options(train.cli, o.train);
    all.push_back(train);
    all.push_back(add_report(app, o.report));
    all.push_back(add_policies(app, o.policies));
    all.push_back(add_sweep(app, o.sweep));
    all.push_back({app.add_subcommand("uci", "UCI engine on stdin/stdout (for chess GUIs)"),
                   [] { return run_uci(); }});
    all.push_back(add_play(app, o.play));
    all.push_back(add_explain(app, o.explain));
    all.push_back(add_rspace(app, o.rspace));
    all.push_back(add_selfplay(app, o.selfplay));
    all.push_back(add_serve(app, o.serve));
    return all;
}

// The command's own failures that escape it: a database refused or failing is a data or I/O
// error, anything else a runtime failure.
int run_guarded(const Command& command) {
    try {
        return command.run();
    } catch (const store::StoreError& e) {
        fmt::print(stderr, "rookie: {}\n", e.what());
        return code(ExitCode::Data);
    } catch (const std::exception& e) {
        fmt::print(stderr, "rookie: {}\n", e.what());
        return code(ExitCode::Failure);
    }
}

}  // namespace

int run_cli(int argc, char** argv) {
    CLI::App app{
        "rookie: a King+Rook vs King engine, tablebase and relational reinforcement learner",
        "rookie"};
    app.set_version_flag("--version", "rookie " + std::string(version()));
    app.require_subcommand(0, 1);
    app.fallthrough(false);
    Options options;
    const std::vector<Command> commands = add_commands(app, options);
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
    for (const Command& command : commands)
        if (*command.cli) return run_guarded(command);
    fmt::print(stderr, "rookie: a subcommand is required (see 'rookie --help')\n");
    return code(ExitCode::Usage);
}

}  // namespace rookie
