// `rookie tablebase build|probe|verify|stats`: the KRK tablebase solved and stored, probed
// FEN by FEN, checked against its conditions and outside references, and its figures beside
// docs/reference.md.

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/fen_input.hpp"
#include "app/json.hpp"
#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "experiments/tablebase_source.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/gaviota.hpp"
#include "tablebase/reference.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/verify.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// "ok" or "MISMATCH" for a figure beside its reference; counts the mismatches.
struct Comparison {
    int mismatches = 0;
    std::string mark(bool same) {
        mismatches += !same;
        return same ? "ok" : "MISMATCH";
    }
};

// The stats table beside docs/reference.md; returns the number of mismatches.
int print_stats(const TablebaseStats& s) {
    Comparison c;
    auto row = [&](std::string_view name, long ours, long ref) {
        fmt::print("  {:<34} {:>9} {:>11}  {}\n", name, ours, ref, c.mark(ours == ref));
    };
    fmt::print("  {:<34} {:>9} {:>11}\n", "", "rookie", "reference");
    row("legal placements, white to move", s.legal[0], reference::LegalWhite);
    row("legal placements, black to move", s.legal[1], reference::LegalBlack);
    row("symmetry classes, white to move", s.unique[0], reference::UniqueWhite);
    row("symmetry classes, black to move", s.unique[1], reference::UniqueBlack);
    row("checkmated (black to move)", s.mated, reference::Mated);
    row("stalemated (black to move)", s.stalemated, reference::Stalemated);
    row("draws (black to move)", s.draws, reference::Draws);
    row("draw classes (black to move)", s.draw_classes, reference::DrawClasses);
    row("white to move, not won", s.white_losses_or_draws, 0);
    row("longest mate, white to move", s.longest[0], reference::Longest);
    row("longest mate, black to move", s.longest[1], reference::Longest);
    const bool mean_ok = std::abs(s.mean_white_dtm - reference::MeanWhiteDtm) < 5e-5;
    fmt::print("  {:<34} {:>9.4f} {:>11.4f}  {}\n", "mean DTM, white to move", s.mean_white_dtm,
               reference::MeanWhiteDtm, c.mark(mean_ok));
    fmt::print("\n  DTM histograms (placements; black also by symmetry class = UCI krkopt)\n");
    fmt::print("  {:>4} {:>9} {:>9}   {:>9} {:>9}   {:>9} {:>9}\n", "dtm", "white", "ref", "black",
               "ref", "classes", "krkopt");
    for (int n = 0; n <= MaxDtm; ++n) {
        const auto k = static_cast<std::size_t>(n);
        const bool same = s.histogram[0][k] == reference::WhiteHistogram[k] &&
                          s.histogram[1][k] == reference::BlackHistogram[k] &&
                          s.black_class_histogram[k] == reference::BlackClassHistogram[k];
        fmt::print("  {:>4} {:>9} {:>9}   {:>9} {:>9}   {:>9} {:>9}  {}\n", n, s.histogram[0][k],
                   reference::WhiteHistogram[k], s.histogram[1][k], reference::BlackHistogram[k],
                   s.black_class_histogram[k], reference::BlackClassHistogram[k], c.mark(same));
    }
    return c.mismatches;
}

Json stats_json(const TablebaseStats& s) {
    auto list = [](const std::array<long, MaxDtm + 1>& h, int from) {
        Json out = Json::array();
        for (int n = from; n <= MaxDtm; ++n) out.push_back(h[static_cast<std::size_t>(n)]);
        return out;
    };
    Json j;
    j["legal_white"] = s.legal[0];
    j["legal_black"] = s.legal[1];
    j["unique_white"] = s.unique[0];
    j["unique_black"] = s.unique[1];
    j["mated"] = s.mated;
    j["stalemated"] = s.stalemated;
    j["draws"] = s.draws;
    j["draw_classes"] = s.draw_classes;
    j["longest_white"] = s.longest[0];
    j["longest_black"] = s.longest[1];
    j["mean_white_dtm"] = s.mean_white_dtm;
    j["white_histogram"] = list(s.histogram[0], 1);
    j["black_histogram"] = list(s.histogram[1], 0);
    j["black_class_histogram"] = list(s.black_class_histogram, 0);
    return j;
}

// A build: the phases' times, the store's, and the table's figures.
struct Build {
    std::string database;
    RetrogradeTimings timings;
    double store_ms = 0;
    TablebaseStats stats;
};

Json to_json(const Build& b) {
    Json j;
    j["database"] = b.database;
    j["phases_ms"] = {{"classify", b.timings.classify * 1e3},
                      {"propagate", b.timings.propagate * 1e3},
                      {"finish", b.timings.finish * 1e3},
                      {"store", b.store_ms}};
    j["rounds"] = b.timings.iterations;
    j["stats"] = stats_json(b.stats);
    return j;
}

// The phases and the stats table; returns the number of figures that differ from the reference.
int print_text(const Build& b) {
    const RetrogradeTimings& t = b.timings;
    fmt::print("KRK tablebase built and stored in '{}'\n\n", b.database);
    fmt::print("  phase                      time\n");
    fmt::print("  classify (mates, draws) {:>8.2f} ms\n", t.classify * 1e3);
    fmt::print("  propagate ({} rounds)    {:>8.2f} ms\n", t.iterations, t.propagate * 1e3);
    fmt::print("  finish                  {:>8.2f} ms\n", t.finish * 1e3);
    fmt::print("  store (one transaction) {:>8.2f} ms\n\n", b.store_ms);
    return print_stats(b.stats);
}

int build(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    Build b;
    b.database = path.string();
    const Tablebase tb = build_tablebase(&b.timings);
    const auto start = Clock::now();
    store::Database db = store::open_for_writing(path);
    const RetrogradeTimings& t = b.timings;
    store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
    b.store_ms = ms_since(start);
    b.stats = compute_stats(tb);
    if (o.json) {
        print_json(to_json(b));
        return code(ExitCode::Success);
    }
    if (const int mismatches = print_text(b)) {
        fmt::print(stderr, "rookie tablebase build: {} figures differ from docs/reference.md\n",
                   mismatches);
        return code(ExitCode::Verification);
    }
    return code(ExitCode::Success);
}

int stats(const TablebaseOptions& o) {
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet);
    const TablebaseStats s = compute_stats(tb);
    if (o.json) {
        print_json(stats_json(s));
        return code(ExitCode::Success);
    }
    return print_stats(s) ? code(ExitCode::Verification) : code(ExitCode::Success);
}

// One probe answer: the table's value of a FEN and its best moves, or why the FEN is refused.
struct ProbeAnswer {
    std::string fen;                   // as given (any bytes)
    std::optional<std::string> error;  // the parser's message for a bad FEN
    char stm = 'w';                    // the side to move as given
    Probe probe;
    // DTM-optimal moves (black: the longest resistance), for the position as given (colours
    // flipped back when black owned the rook).
    std::vector<std::string> uci, san;
};

ProbeAnswer probe_fen(const Tablebase& tb, const std::string& fen) {
    ProbeAnswer a;
    a.fen = fen;
    const auto parsed = parse_fen_oriented(fen);
    if (!parsed) {
        a.error = parsed.error();
        return a;
    }
    const Position& p = parsed->position;
    a.probe = tb.probe(p);
    for (Move m : tb.best_moves(p)) {
        a.uci.push_back(to_uci(parsed->to_original(m)));
        a.san.push_back(to_san(*parsed, m));
    }
    a.stm = (p.side_to_move == Color::White) != parsed->flipped ? 'w' : 'b';
    return a;
}

std::string_view result_name(Outcome outcome) {
    switch (outcome) {
        case Outcome::Win:
            return "win";
        case Outcome::Draw:
            return "draw";
        case Outcome::Mated:
            return "mated";
    }
    return "";
}

Json to_json(const ProbeAnswer& a) {
    Json j;
    j["fen"] = a.fen;
    if (a.error) {
        j["error"] = *a.error;
        return j;
    }
    j["stm"] = std::string(1, a.stm);
    j["result"] = result_name(a.probe.outcome);
    j["dtm"] = value_or_null(a.probe.dtm);
    j["best"] = a.uci;
    return j;
}

// The answer as one line on stdout, or a bad FEN's message on stderr naming `where` it was.
void print_text(const ProbeAnswer& a, std::string_view where) {
    if (a.error) {
        fmt::print(stderr, "rookie tablebase probe: {}: bad FEN: {}\n", where, *a.error);
        return;
    }
    std::string line = describe(a.probe);
    if (a.probe.outcome == Outcome::Win && !a.san.empty())
        line += fmt::format(" ({})", fmt::join(a.san, " "));
    fmt::print("{}\n", line);
}

// Answers one FEN in text or JSON; false on a bad FEN.
bool probe_one(const Tablebase& tb, const std::string& fen, std::string_view where, bool json) {
    const ProbeAnswer a = probe_fen(tb, fen);
    if (json)
        print_json(to_json(a));
    else
        print_text(a, where);
    return !a.error;
}

int probe(const TablebaseOptions& o) {
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet);
    const bool all_good = for_each_fen(o.fens, [&](const std::string& fen, std::string_view where) {
        return probe_one(tb, fen, where, o.json);
    });
    return all_good ? code(ExitCode::Success) : code(ExitCode::Data);
}

void print_report(std::string_view what, const VerifyReport& r) {
    fmt::print("{}: {} positions checked, {} errors\n", what, r.checked, r.errors);
    for (const auto& e : r.first) fmt::print("  {}\n", e);
}

int verify(const TablebaseOptions& o) {
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet);
    bool ok = true;
    auto start = Clock::now();
    const VerifyReport consistency = check_consistency(tb);
    print_report(fmt::format("consistency ({:.0f} ms)", ms_since(start)), consistency);
    ok &= consistency.errors == 0;
    if (o.krkopt) {
        std::ifstream in(*o.krkopt);
        if (!in) {
            fmt::print(stderr, "rookie tablebase verify: cannot read '{}'\n", *o.krkopt);
            return code(ExitCode::Data);
        }
        const VerifyReport krkopt = check_krkopt(tb, in);
        print_report("krkopt " + *o.krkopt, krkopt);
        ok &= krkopt.errors == 0 && krkopt.checked == reference::UniqueBlack;
    }
    if (o.gaviota) {
        start = Clock::now();
        GaviotaComparison g;
        try {
            g = compare_with_gaviota(tb, *o.gaviota);
        } catch (const std::runtime_error& e) {
            fmt::print(stderr, "rookie tablebase verify: {}\n", e.what());
            return code(ExitCode::Data);
        }
        fmt::print("gaviota {} ({:.0f} ms): {} positions compared, {} disagreements\n", *o.gaviota,
                   ms_since(start), g.compared, g.disagreements);
        for (const auto& d : g.first)
            fmt::print("  {}: rookie {}, gaviota {}\n", to_fen(position_from_index(d.index)),
                       d.ours, d.gaviota);
        ok &= g.disagreements == 0;
    }
    return ok ? code(ExitCode::Success) : code(ExitCode::Verification);
}

}  // namespace

int run_tablebase(const TablebaseOptions& o) {
    if (o.size != 8) return run_sized_tablebase(o);
    if (o.action == "build") return build(o);
    if (o.action == "probe") return probe(o);
    if (o.action == "verify") return verify(o);
    return stats(o);
}

}  // namespace rookie
