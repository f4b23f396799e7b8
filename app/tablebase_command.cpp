#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/tablebase_source.hpp"
#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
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

// The stats table beside REFERENCE.md; returns the number of mismatches.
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

std::string stats_json(const TablebaseStats& s) {
    auto list = [](const std::array<long, MaxDtm + 1>& h, int from) {
        std::string out = "[";
        for (int n = from; n <= MaxDtm; ++n)
            out += fmt::format("{}{}", n > from ? "," : "", h[static_cast<std::size_t>(n)]);
        return out + "]";
    };
    return fmt::format(
        "{{\"legal_white\":{},\"legal_black\":{},\"unique_white\":{},\"unique_black\":{},"
        "\"mated\":{},\"stalemated\":{},\"draws\":{},\"draw_classes\":{},\"longest_white\":{},"
        "\"longest_black\":{},\"mean_white_dtm\":{:.6f},\"white_histogram\":{},"
        "\"black_histogram\":{},\"black_class_histogram\":{}}}",
        s.legal[0], s.legal[1], s.unique[0], s.unique[1], s.mated, s.stalemated, s.draws,
        s.draw_classes, s.longest[0], s.longest[1], s.mean_white_dtm, list(s.histogram[0], 1),
        list(s.histogram[1], 0), list(s.black_class_histogram, 0));
}

int build(const TablebaseOptions& o) {
    const auto path = store::database_path(o.db);
    RetrogradeTimings t;
    const Tablebase tb = build_tablebase(&t);
    auto start = Clock::now();
    store::Database db = store::open_for_writing(path);
    store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
    const double store_ms = ms_since(start);
    const TablebaseStats s = compute_stats(tb);
    if (o.json) {
        fmt::print(
            "{{\"database\":{},\"phases_ms\":{{\"classify\":{:.3f},\"propagate\":{:.3f},"
            "\"finish\":{:.3f},\"store\":{:.3f}}},\"rounds\":{},\"stats\":{}}}\n",
            json_string(path.string()), t.classify * 1e3, t.propagate * 1e3, t.finish * 1e3,
            store_ms, t.iterations, stats_json(s));
        return code(ExitCode::Success);
    }
    fmt::print("KRK tablebase built and stored in '{}'\n\n", path.string());
    fmt::print("  phase                      time\n");
    fmt::print("  classify (mates, draws) {:>8.2f} ms\n", t.classify * 1e3);
    fmt::print("  propagate ({} rounds)    {:>8.2f} ms\n", t.iterations, t.propagate * 1e3);
    fmt::print("  finish                  {:>8.2f} ms\n", t.finish * 1e3);
    fmt::print("  store (one transaction) {:>8.2f} ms\n\n", store_ms);
    const int mismatches = print_stats(s);
    if (mismatches) {
        fmt::print(stderr, "rookie tablebase build: {} figures differ from REFERENCE.md\n",
                   mismatches);
        return code(ExitCode::Verification);
    }
    return code(ExitCode::Success);
}

int stats(const TablebaseOptions& o) {
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet);
    const TablebaseStats s = compute_stats(tb);
    if (o.json) {
        fmt::print("{}\n", stats_json(s));
        return code(ExitCode::Success);
    }
    return print_stats(s) ? code(ExitCode::Verification) : code(ExitCode::Success);
}

// One probe answer, in text or JSON; false on a bad FEN (reported as the mode wants).
bool probe_one(const Tablebase& tb, const std::string& fen, const std::string& where, bool json) {
    const auto parsed = parse_fen_oriented(fen);
    if (!parsed) {
        if (json)
            fmt::print("{{\"fen\":{},\"error\":{}}}\n", json_string(fen),
                       json_string(parsed.error()));
        else
            fmt::print(stderr, "rookie tablebase probe: {}: bad FEN: {}\n", where, parsed.error());
        return false;
    }
    const Position& p = parsed->position;
    const Probe probe = tb.probe(p);
    // Moves are written for the position as given (colours flipped back when black owned the rook).
    std::vector<std::string> uci, san;
    for (Move m : tb.best_moves(p)) {
        uci.push_back(to_uci(parsed->to_original(m)));
        san.push_back(to_san(*parsed, m));
    }
    const char stm = (p.side_to_move == Color::White) != parsed->flipped ? 'w' : 'b';
    if (json) {
        std::string best = "[";
        for (std::size_t i = 0; i < uci.size(); ++i) best += (i ? "," : "") + json_string(uci[i]);
        best += "]";
        const char* result = probe.outcome == Outcome::Win    ? "win"
                             : probe.outcome == Outcome::Draw ? "draw"
                                                              : "mated";
        fmt::print("{{\"fen\":{},\"stm\":\"{}\",\"result\":\"{}\",\"dtm\":{},\"best\":{}}}\n",
                   json_string(fen), stm, result, probe.dtm ? std::to_string(*probe.dtm) : "null",
                   best);
        return true;
    }
    std::string line = describe(probe);
    if (probe.outcome == Outcome::Win && !san.empty()) {
        line += " (";
        for (std::size_t i = 0; i < san.size(); ++i) line += (i ? " " : "") + san[i];
        line += ")";
    }
    fmt::print("{}\n", line);
    return true;
}

int probe(const TablebaseOptions& o) {
    const Tablebase tb = load_tablebase(store::database_path(o.db), o.quiet);
    bool all_good = true;
    if (!o.fens.empty()) {
        for (std::size_t i = 0; i < o.fens.size(); ++i)
            all_good &= probe_one(tb, o.fens[i], fmt::format("argument {}", i + 1), o.json);
    } else {
        std::string line;
        for (long n = 1; std::getline(std::cin, line); ++n) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.find_first_not_of(" \t") == std::string::npos) continue;
            all_good &= probe_one(tb, line, fmt::format("line {}", n), o.json);
            std::fflush(stdout);
        }
    }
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
    if (o.action == "build") return build(o);
    if (o.action == "probe") return probe(o);
    if (o.action == "verify") return verify(o);
    return stats(o);
}

}  // namespace rookie
