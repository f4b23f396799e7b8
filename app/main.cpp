// The `rookie` command line. CLI11 is confined to this translation unit (it compiles slowly);
// the subcommands themselves live in *_command.cpp behind app/commands.hpp.

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/exit_code.hpp"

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
    bench_cmd->add_option("what", bench.what, "Which benchmark: perft or all")
        ->check(CLI::IsMember({"perft", "all"}))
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

    if (*perft_cmd) return rookie::run_perft(perft);
    if (*bench_cmd) {
        bench.stockfish = !no_stockfish;
        return rookie::run_bench(bench);
    }
    if (*demo_cmd) return rookie::run_demo();

    fmt::print(stderr, "rookie: a subcommand is required (see 'rookie --help')\n");
    return code(ExitCode::Usage);
}
