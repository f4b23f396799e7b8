#include "experiments/probe_text.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "board/fen.hpp"
#include "board/index.hpp"
#include "tablebase/reference.hpp"
#include "tablebase/sized_reference.hpp"

namespace rookie {

namespace {

// "ok" or "MISMATCH" for a figure beside its reference; counts the mismatches.
struct Comparison {
    int mismatches = 0;
    std::string mark(bool same) {
        mismatches += !same;
        return same ? "ok" : "MISMATCH";
    }
};

// The 8x8 histograms by DTM beside docs/reference.md's.
void print_histograms(const TablebaseStats& s, Comparison& c) {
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
}

// The n x n symmetry classes by plies to mate beside OEIS A358339, where it has them.
void print_ply_classes(const sized::SizedStats& s, Comparison& c) {
    const auto oeis = sized::reference::ply_classes(s.size);
    if (s.ply_classes.empty()) return;
    fmt::print("\n  positions up to symmetry by plies to mate (OEIS A358339 where it has them)\n");
    fmt::print("  {:>5} {:>9} {:>9}\n", "plies", "rookie", "A358339");
    for (std::size_t k = 0; k < s.ply_classes.size(); ++k) {
        if (k < oeis.size())
            fmt::print("  {:>5} {:>9} {:>9}  {}\n", k, s.ply_classes[k], oeis[k],
                       c.mark(s.ply_classes[k] == oeis[k]));
        else
            fmt::print("  {:>5} {:>9} {:>9}\n", k, s.ply_classes[k], "-");
    }
}

void print_report(std::string_view what, const VerifyReport& r) {
    fmt::print("{}: {} positions checked, {} errors\n", what, r.checked, r.errors);
    for (const auto& e : r.first) fmt::print("  {}\n", e);
}

}  // namespace

int print_stats(const TablebaseStats& s) {
    Comparison c;
    fmt::print("  {:<34} {:>9} {:>11}\n", "", "rookie", "reference");
    for (const auto& r : reference_counts(s))
        fmt::print("  {:<34} {:>9} {:>11}  {}\n", r.figure, r.rookie, r.reference,
                   c.mark(r.rookie == r.reference));
    const bool mean_ok = std::abs(s.mean_white_dtm - reference::MeanWhiteDtm) < 5e-5;
    fmt::print("  {:<34} {:>9.4f} {:>11.4f}  {}\n", "mean DTM, white to move", s.mean_white_dtm,
               reference::MeanWhiteDtm, c.mark(mean_ok));
    print_histograms(s, c);
    return c.mismatches;
}

int print_stats(const sized::SizedStats& s) {
    Comparison c;
    const auto ref = sized::reference::independent_counts(s.size);
    const auto longest = sized::reference::longest_mate(s.size);
    auto row = [&](std::string_view name, long ours, std::optional<long> theirs,
                   std::string_view source) {
        if (theirs)
            fmt::print("  {:<34} {:>11} {:>11}  {} ({})\n", name, ours, *theirs,
                       c.mark(ours == *theirs), source);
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
                   s.mean_white_dtm, ref->mean_white_dtm, c.mark(same));
    } else {
        fmt::print("  {:<34} {:>11.4f} {:>11}\n", "mean DTM, white to move", s.mean_white_dtm, "-");
    }
    print_ply_classes(s, c);
    return c.mismatches;
}

int print_build(const TablebaseBuild& b) {
    const RetrogradeTimings& t = b.timings;
    fmt::print("KRK tablebase built and stored in '{}'\n\n", b.database);
    fmt::print("  phase                      time\n");
    fmt::print("  classify (mates)        {:>8.2f} ms\n", t.classify * 1e3);
    fmt::print("  propagate ({} rounds)    {:>8.2f} ms\n", t.iterations, t.propagate * 1e3);
    fmt::print("  finish (draws)          {:>8.2f} ms\n", t.finish * 1e3);
    fmt::print("  store (one transaction) {:>8.2f} ms\n\n", b.store_ms);
    return print_stats(b.stats);
}

int print_build(const SizedTablebaseBuild& b) {
    const sized::SizedTimings& t = b.timings;
    fmt::print("{0}x{0} KRK tablebase built and stored in '{1}'\n\n", b.size, b.database);
    fmt::print("  classify               {:>9.2f} ms\n", t.classify * 1e3);
    fmt::print("  propagate ({} rounds)  {:>9.2f} ms\n", t.rounds, t.propagate * 1e3);
    fmt::print("  build                  {:>9.2f} ms  ({:.1f} MiB working memory)\n", b.build_ms,
               double(t.working_bytes) / (1 << 20));
    fmt::print("  store (one transaction){:>9.2f} ms\n\n", b.store_ms);
    return print_stats(b.stats);
}

std::string probe_line(const ProbeAnswer& a) {
    std::string line = describe(a.probe);
    const std::vector<std::string> san = a.best_san();
    if (a.probe.outcome == Outcome::Win && !san.empty())
        line += fmt::format(" ({})", fmt::join(san, " "));
    return line;
}

void print_verification(const TablebaseVerification& v) {
    print_report(fmt::format("consistency ({:.0f} ms)", v.consistency_ms), v.consistency);
    if (v.krkopt) print_report("krkopt " + *v.krkopt_file, *v.krkopt);
    if (!v.gaviota) return;
    const GaviotaComparison& g = *v.gaviota;
    fmt::print("gaviota {} ({:.0f} ms): {} positions compared, {} disagreements\n",
               *v.gaviota_directory, v.gaviota_ms, g.compared, g.disagreements);
    for (const auto& d : g.first)
        fmt::print("  {}: rookie {}, gaviota {}\n", to_fen(position_from_index(d.index)), d.ours,
                   d.gaviota);
}

void print_verification(const SizedVerification& v) {
    fmt::print("{}x{} consistency ({:.0f} ms): {} positions checked, {} errors\n", v.size, v.size,
               v.consistency_ms, v.consistency.checked, v.consistency.errors);
    for (const auto& e : v.consistency.first) fmt::print("  {}\n", e);
}

}  // namespace rookie
