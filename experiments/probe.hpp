#pragma once
// The tablebase service: the KRK table solved and stored, probed FEN by FEN, checked against
// its conditions and outside references, and counted, on the 8x8 board and on n x n ones.
// `rookie tablebase` parses, calls one of these and renders the result (experiments/
// probe_text.hpp as text, experiments/probe_json.hpp as JSON); a server or the Python module
// would hold a table in memory and call probe_fen for each request.
//
//   const Tablebase tb = load_tablebase(path, quiet);    // experiments/tablebase_source.hpp
//   const ProbeAnswer a = probe_fen(tb, "8/8/8/8/8/2k5/8/K6R w - - 0 1");
//   a.probe;                                             // mate in n, draw or checkmated
//   a.moves;                                             // every legal move, valued
//
// Values are the table's (tablebase/tablebase.hpp): depths to mate in moves of the side with
// the rook, whichever colour it is in the FEN given.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/refusal.hpp"  // Refusal
#include "tablebase/gaviota.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"
#include "tablebase/verify.hpp"

namespace rookie {

// ---- build and stats ----

/// An 8x8 build: the solver's phases, the store's time, and the table's figures.
struct TablebaseBuild {
    std::string database;
    RetrogradeTimings timings;
    double store_ms = 0;
    TablebaseStats stats;
};

/// An n x n build: the same, with the whole solve timed and its working memory.
struct SizedTablebaseBuild {
    std::string database;
    int size = 0;
    sized::SizedTimings timings;
    double build_ms = 0, store_ms = 0;
    sized::SizedStats stats;
};

/// Solves the 8x8 table and stores it in the database at `path` (replacing a stored one).
/// Throws store::StoreError when the file is refused.
[[nodiscard]] TablebaseBuild build_and_store(const std::filesystem::path& path);
/// The same for the n x n board (n != 8), stored as one blob per side.
[[nodiscard]] SizedTablebaseBuild build_and_store(const std::filesystem::path& path, int size);

/// The n x n table's figures; the symmetry classes by plies (a pass over 8 images of every
/// position) only where OEIS A358339 has a row to hold them against.
[[nodiscard]] sized::SizedStats sized_stats(const sized::SizedTablebase& tb);

/// One of the 8x8 table's counts beside the figure docs/reference.md publishes for it.
struct ReferenceCount {
    std::string_view figure;
    long rookie = 0, reference = 0;
};
/// The 8x8 table's counts against docs/reference.md, in the order `tablebase stats` and the
/// report list them (the mean DTM and the histograms are compared on their own).
[[nodiscard]] std::vector<ReferenceCount> reference_counts(const TablebaseStats& s);

// ---- probe ----

/// A legal move of a probed position and the value of the position it leads to.
struct ProbeMove {
    std::string uci, san;  // as a move of the position as given (colours flipped back)
    Probe after;           // the table's value once it is played
    bool best = false;     // DTM-optimal (black: the longest resistance)
};

/// One probe answer: the table's value of a FEN and each legal move with its value, or why the
/// FEN is refused. Every renderer (text, JSON) starts from this.
struct ProbeAnswer {
    std::string fen;                   // as given (any bytes)
    std::optional<std::string> error;  // the parser's message for a bad FEN
    int size = 8;                      // the board's n
    char stm = 'w';                    // the side to move as given
    Probe probe;
    std::vector<ProbeMove> moves;  // in move generation order

    /// The best moves' UCI or SAN, in move generation order.
    [[nodiscard]] std::vector<std::string> best_uci() const;
    [[nodiscard]] std::vector<std::string> best_san() const;
};

/// The answer for a FEN on 8x8 (either side may own the rook) or on the table's n x n board.
[[nodiscard]] ProbeAnswer probe_fen(const Tablebase& tb, const std::string& fen);
[[nodiscard]] ProbeAnswer probe_fen(const sized::SizedTablebase& tb, const std::string& fen);

// ---- verify ----

/// The outside references an 8x8 verification also checks against.
struct VerifyRequest {
    std::optional<std::string> krkopt;   // the UCI krkopt data file
    std::optional<std::string> gaviota;  // a directory of Gaviota tables
};

/// An 8x8 verification: the table's own conditions, and each reference asked for. A
/// reference that cannot be read refuses the rest; the checks before it stand.
struct TablebaseVerification {
    VerifyReport consistency;
    double consistency_ms = 0;
    std::optional<std::string> krkopt_file;
    std::optional<VerifyReport> krkopt;
    std::optional<std::string> gaviota_directory;
    std::optional<GaviotaComparison> gaviota;
    double gaviota_ms = 0;
    std::optional<Refusal> refusal;  // Data: a file or directory that cannot be used

    /// No error, every krkopt class checked, no Gaviota disagreement (refusal aside).
    [[nodiscard]] bool passed() const;
};

/// An n x n verification: the table's own conditions.
struct SizedVerification {
    int size = 0;
    VerifyReport consistency;
    double consistency_ms = 0;

    [[nodiscard]] bool passed() const { return consistency.errors == 0; }
};

[[nodiscard]] TablebaseVerification verify(const Tablebase& tb, const VerifyRequest& request);
[[nodiscard]] SizedVerification verify(const sized::SizedTablebase& tb);

/// Why an n x n board (size != 8) cannot check what `request` asks (the references are of the
/// 8x8 table): a Usage refusal, or none.
[[nodiscard]] std::optional<Refusal> check_sized_verify(const VerifyRequest& request);

}  // namespace rookie
