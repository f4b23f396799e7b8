// `rookie tablebase build|probe|verify|stats [--size N]`: the KRK tablebase solved and stored,
// probed FEN by FEN, checked against its conditions and outside references, and its figures
// beside their references, on 8x8 or n x n. The command parses nothing itself (app/cli.cpp
// did): it makes one call of the tablebase service (experiments/probe.hpp) and renders the
// answer as text (experiments/probe_text.hpp) or JSON (experiments/probe_json.hpp).

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/fen_input.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/probe.hpp"
#include "experiments/probe_json.hpp"
#include "experiments/probe_text.hpp"
#include "experiments/tablebase_source.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

constexpr int Success = code(ExitCode::Success);

// JSON: the build's figures. Text: the phases and the figures beside their references, failing
// when any differs.
template <class Build>
int render_build(const TablebaseOptions& o, const Build& b, std::string_view references) {
    if (o.json) {
        print_json(build_json(b));
        return Success;
    }
    if (const int mismatches = print_build(b)) {
        fmt::print(stderr, "rookie tablebase build: {} figures differ from {}\n", mismatches,
                   references);
        return code(ExitCode::Verification);
    }
    return Success;
}

int build(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    if (o.size == 8) return render_build(o, build_and_store(path), "docs/reference.md");
    return render_build(o, build_and_store(path, o.size), "their references");
}

template <class Stats>
int render_stats(const TablebaseOptions& o, const Stats& s) {
    if (o.json) {
        print_json(stats_json(s));
        return Success;
    }
    return print_stats(s) ? code(ExitCode::Verification) : Success;
}

int stats(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    if (o.size == 8) return render_stats(o, compute_stats(load_tablebase(path, o.quiet)));
    return render_stats(o, sized_stats(load_sized_tablebase(path, o.size, o.quiet)));
}

// Each FEN answered as it comes, one line each: JSON, or text with a bad FEN's message on
// stderr naming where it was.
template <class Table>
int probe_each(const TablebaseOptions& o, const Table& tb) {
    const bool all_good = for_each_fen(o.fens, [&](const std::string& fen, std::string_view where) {
        const ProbeAnswer a = probe_fen(tb, fen);
        if (o.json)
            print_json(probe_json(a));
        else if (a.error)
            fmt::print(stderr, "rookie tablebase probe: {}: bad FEN: {}\n", where, *a.error);
        else
            fmt::print("{}\n", probe_line(a));
        return !a.error;
    });
    return all_good ? Success : code(ExitCode::Data);
}

int probe(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    if (o.size == 8) return probe_each(o, load_tablebase(path, o.quiet));
    return probe_each(o, load_sized_tablebase(path, o.size, o.quiet));
}

int verify_table(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    const VerifyRequest request{o.krkopt, o.gaviota};
    if (o.size != 8) {
        // The references are of the 8x8 table: refused before the table is loaded.
        if (const auto refusal = check_sized_verify(request))
            return refuse("tablebase verify", *refusal);
        const SizedVerification v = verify(load_sized_tablebase(path, o.size, o.quiet));
        print_verification(v);
        return v.passed() ? Success : code(ExitCode::Verification);
    }
    const TablebaseVerification v = verify(load_tablebase(path, o.quiet), request);
    print_verification(v);
    if (v.refusal) return refuse("tablebase verify", *v.refusal);
    return v.passed() ? Success : code(ExitCode::Verification);
}

}  // namespace

int run_tablebase(const TablebaseOptions& o) {
    if (o.action == "build") return build(o);
    if (o.action == "probe") return probe(o);
    if (o.action == "verify") return verify_table(o);
    return stats(o);
}

}  // namespace rookie
