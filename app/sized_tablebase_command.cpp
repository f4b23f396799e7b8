// `rookie tablebase build|probe|verify|stats --size N` for n != 8: the n x n tablebase solved,
// stored as one blob per side, probed, checked, and its counts beside the published sequences
// (tablebase/sized_reference.hpp).

#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/fen_input.hpp"
#include "app/json.hpp"
#include "board/sized_notation.hpp"
#include "experiments/tablebase_source.hpp"
#include "store/rookie_db.hpp"
#include "store/sized_tablebase_table.hpp"
#include "tablebase/sized_reference.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;
using sized::SizedStats;
using sized::SizedTablebase;

double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The symmetry classes by plies cost a pass over 8 images of every position: they are counted
// where A358339 has a row to hold them against.
constexpr int ClassesUpTo = 11;

// The counts beside their references; returns the number of mismatches.
int print_stats(const SizedStats& s) {
    int mismatches = 0;
    const auto ref = sized::reference::independent_counts(s.size);
    const auto longest = sized::reference::longest_mate(s.size);
    auto mark = [&](bool same) {
        mismatches += !same;
        return same ? "ok" : "MISMATCH";
    };
    auto row = [&](std::string_view name, long ours, std::optional<long> theirs,
                   std::string_view source) {
        if (theirs)
            fmt::print("  {:<34} {:>11} {:>11}  {} ({})\n", name, ours, *theirs,
                       mark(ours == *theirs), source);
        else
            fmt::print("  {:<34} {:>11} {:>11}\n", name, ours, "-");
    };
    auto opt = [&](auto member) -> std::optional<long> {
        if (!ref) return std::nullopt;
        return static_cast<long>((*ref).*member);
    };
    using C = sized::reference::Counts;
    fmt::print("  {}x{} board{:<22} {:>11} {:>11}\n", s.size, s.size, "", "rookie", "reference");
    row("legal placements, white to move", s.legal[0], opt(&C::legal_white), "REFERENCE.md");
    row("legal placements, black to move", s.legal[1], opt(&C::legal_black), "REFERENCE.md");
    row("checkmated (black to move)", s.mated, opt(&C::mated), "REFERENCE.md");
    row("stalemated (black to move)", s.stalemated, opt(&C::stalemated), "REFERENCE.md");
    row("draws (black to move)", s.draws, opt(&C::draws), "REFERENCE.md");
    row("white to move, not won", s.white_not_won, 0L, "Janicic et al.");
    row("longest mate, white to move", s.longest,
        longest ? std::optional<long>(*longest) : std::nullopt, "OEIS A225552");
    if (ref) {
        const bool same = std::abs(s.mean_white_dtm - ref->mean_white_dtm) < 5e-5;
        fmt::print("  {:<34} {:>11.4f} {:>11.4f}  {} (REFERENCE.md)\n", "mean DTM, white to move",
                   s.mean_white_dtm, ref->mean_white_dtm, mark(same));
    } else {
        fmt::print("  {:<34} {:>11.4f} {:>11}\n", "mean DTM, white to move", s.mean_white_dtm, "-");
    }
    const auto oeis = sized::reference::ply_classes(s.size);
    if (!s.ply_classes.empty()) {
        fmt::print(
            "\n  positions up to symmetry by plies to mate (OEIS A358339 where it has them)\n");
        fmt::print("  {:>5} {:>9} {:>9}\n", "plies", "rookie", "A358339");
        for (std::size_t k = 0; k < s.ply_classes.size(); ++k) {
            if (k < oeis.size())
                fmt::print("  {:>5} {:>9} {:>9}  {}\n", k, s.ply_classes[k], oeis[k],
                           mark(s.ply_classes[k] == oeis[k]));
            else
                fmt::print("  {:>5} {:>9} {:>9}\n", k, s.ply_classes[k], "-");
        }
    }
    return mismatches;
}

Json stats_json(const SizedStats& s) {
    Json j;
    j["size"] = s.size;
    j["legal_white"] = s.legal[0];
    j["legal_black"] = s.legal[1];
    j["mated"] = s.mated;
    j["stalemated"] = s.stalemated;
    j["draws"] = s.draws;
    j["white_not_won"] = s.white_not_won;
    j["longest_white"] = s.longest;
    j["mean_white_dtm"] = s.mean_white_dtm;
    Json white = Json::array(), black = Json::array(), plies = Json::array();
    for (std::size_t d = 1; d < s.white_histogram.size(); ++d)
        white.push_back(s.white_histogram[d]);
    for (long c : s.black_histogram) black.push_back(c);
    for (long c : s.ply_classes) plies.push_back(c);
    j["white_histogram"] = white;
    j["black_histogram"] = black;
    if (!s.ply_classes.empty()) j["ply_classes"] = plies;
    return j;
}

int build(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    sized::SizedTimings t;
    const auto start = Clock::now();
    const SizedTablebase tb = sized::build_sized_tablebase(o.size, &t);
    const double build_ms = ms_since(start);
    const auto stored = Clock::now();
    store::Database db = store::open_for_writing(path);
    store::write_sized_tablebase(db, o.size, tb.values(Color::White), tb.values(Color::Black),
                                 build_ms / 1e3);
    const double store_ms = ms_since(stored);
    const SizedStats s = sized::compute_stats(tb, o.size <= ClassesUpTo);
    if (o.json) {
        Json j;
        j["database"] = path.string();
        j["size"] = o.size;
        j["phases_ms"] = {{"classify", t.classify * 1e3},
                          {"propagate", t.propagate * 1e3},
                          {"build", build_ms},
                          {"store", store_ms}};
        j["rounds"] = t.rounds;
        j["working_bytes"] = t.working_bytes;
        j["stats"] = stats_json(s);
        print_json(j);
        return code(ExitCode::Success);
    }
    fmt::print("{0}x{0} KRK tablebase built and stored in '{1}'\n\n", o.size, path.string());
    fmt::print("  classify               {:>9.2f} ms\n", t.classify * 1e3);
    fmt::print("  propagate ({} rounds)  {:>9.2f} ms\n", t.rounds, t.propagate * 1e3);
    fmt::print("  build                  {:>9.2f} ms  ({:.1f} MiB working memory)\n", build_ms,
               double(t.working_bytes) / (1 << 20));
    fmt::print("  store (one transaction){:>9.2f} ms\n\n", store_ms);
    if (const int mismatches = print_stats(s)) {
        fmt::print(stderr, "rookie tablebase build: {} figures differ from their references\n",
                   mismatches);
        return code(ExitCode::Verification);
    }
    return code(ExitCode::Success);
}

int stats(const TablebaseOptions& o) {
    const SizedTablebase tb = load_sized_tablebase(store::database_path(o.db), o.size, o.quiet);
    const SizedStats s = sized::compute_stats(tb, o.size <= ClassesUpTo);
    if (o.json) {
        print_json(stats_json(s));
        return code(ExitCode::Success);
    }
    return print_stats(s) ? code(ExitCode::Verification) : code(ExitCode::Success);
}

std::string_view result_name(Outcome outcome) {
    return outcome == Outcome::Win ? "win" : outcome == Outcome::Draw ? "draw" : "mated";
}

// One FEN answered in text or JSON; false on a bad FEN.
bool probe_one(const SizedTablebase& tb, const std::string& fen, std::string_view where,
               bool json) {
    const auto parsed = sized::parse_fen(fen, tb.size());
    if (!parsed) {
        if (json) {
            Json j;
            j["fen"] = fen;
            j["error"] = parsed.error();
            print_json(j);
        } else {
            fmt::print(stderr, "rookie tablebase probe: {}: bad FEN: {}\n", where, parsed.error());
        }
        return false;
    }
    const sized::Position& p = *parsed;
    const Probe probe = tb.probe(p);
    std::vector<std::string> uci, san;
    for (sized::Move m : tb.best_moves(p)) {
        uci.push_back(sized::to_uci(m));
        san.push_back(sized::to_san(p, m));
    }
    if (json) {
        Json j;
        j["fen"] = fen;
        j["size"] = tb.size();
        j["stm"] = p.side_to_move == Color::White ? "w" : "b";
        j["result"] = result_name(probe.outcome);
        j["dtm"] = value_or_null(probe.dtm);
        j["best"] = uci;
        print_json(j);
    } else {
        std::string line = describe(probe);
        if (probe.outcome == Outcome::Win && !san.empty())
            line += fmt::format(" ({})", fmt::join(san, " "));
        fmt::print("{}\n", line);
    }
    return true;
}

int probe(const TablebaseOptions& o) {
    const SizedTablebase tb = load_sized_tablebase(store::database_path(o.db), o.size, o.quiet);
    const bool all_good = for_each_fen(o.fens, [&](const std::string& fen, std::string_view where) {
        return probe_one(tb, fen, where, o.json);
    });
    return all_good ? code(ExitCode::Success) : code(ExitCode::Data);
}

int verify(const TablebaseOptions& o) {
    if (o.gaviota || o.krkopt) {
        fmt::print(stderr, "rookie tablebase verify: --{} checks the 8x8 table only (--size 8)\n",
                   o.gaviota ? "gaviota" : "krkopt");
        return code(ExitCode::Usage);
    }
    const SizedTablebase tb = load_sized_tablebase(store::database_path(o.db), o.size, o.quiet);
    const auto start = Clock::now();
    const VerifyReport r = sized::check_consistency(tb);
    fmt::print("{}x{} consistency ({:.0f} ms): {} positions checked, {} errors\n", o.size, o.size,
               ms_since(start), r.checked, r.errors);
    for (const auto& e : r.first) fmt::print("  {}\n", e);
    return r.errors == 0 ? code(ExitCode::Success) : code(ExitCode::Verification);
}

}  // namespace

int run_sized_tablebase(const TablebaseOptions& o) {
    if (o.action == "build") return build(o);
    if (o.action == "probe") return probe(o);
    if (o.action == "verify") return verify(o);
    return stats(o);
}

}  // namespace rookie
