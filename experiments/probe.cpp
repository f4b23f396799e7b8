#include "experiments/probe.hpp"

#include <chrono>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "store/rookie_db.hpp"
#include "store/sized_tablebase_table.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/reference.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The symmetry classes by plies cost a pass over 8 images of every position: they are counted
// where A358339 has a row to hold them against.
constexpr int ClassesUpTo = 11;

// Whether `m` is among `best` (a handful of moves at most).
template <class Move, class List>
bool contains(const List& best, Move m) {
    for (Move b : best)
        if (b == m) return true;
    return false;
}

}  // namespace

TablebaseBuild build_and_store(const std::filesystem::path& path) {
    TablebaseBuild b;
    b.database = path.string();
    const Tablebase tb = build_tablebase(&b.timings);
    const auto start = Clock::now();
    store::Database db = store::open_for_writing(path);
    const RetrogradeTimings& t = b.timings;
    store::write_tablebase(db, tb.values(), t.classify + t.propagate + t.finish);
    b.store_ms = ms_since(start);
    b.stats = compute_stats(tb);
    return b;
}

std::vector<ReferenceCount> reference_counts(const TablebaseStats& s) {
    return {
        {"legal placements, white to move", s.legal[0], reference::LegalWhite},
        {"legal placements, black to move", s.legal[1], reference::LegalBlack},
        {"symmetry classes, white to move", s.unique[0], reference::UniqueWhite},
        {"symmetry classes, black to move", s.unique[1], reference::UniqueBlack},
        {"checkmated (black to move)", s.mated, reference::Mated},
        {"stalemated (black to move)", s.stalemated, reference::Stalemated},
        {"draws (black to move)", s.draws, reference::Draws},
        {"draw classes (black to move)", s.draw_classes, reference::DrawClasses},
        {"white to move, not won", s.white_losses_or_draws, 0},
        {"longest mate, white to move", s.longest[0], reference::Longest},
        {"longest mate, black to move", s.longest[1], reference::Longest},
    };
}

SizedTablebaseBuild build_and_store(const std::filesystem::path& path, int size) {
    SizedTablebaseBuild b;
    b.database = path.string();
    b.size = size;
    const auto start = Clock::now();
    const sized::SizedTablebase tb = sized::build_sized_tablebase(size, &b.timings);
    b.build_ms = ms_since(start);
    const auto stored = Clock::now();
    store::Database db = store::open_for_writing(path);
    store::write_sized_tablebase(db, size, tb.values(Color::White), tb.values(Color::Black),
                                 b.build_ms / 1e3);
    b.store_ms = ms_since(stored);
    b.stats = sized_stats(tb);
    return b;
}

sized::SizedStats sized_stats(const sized::SizedTablebase& tb) {
    return sized::compute_stats(tb, tb.size() <= ClassesUpTo);
}

std::vector<std::string> ProbeAnswer::best_uci() const {
    std::vector<std::string> out;
    for (const auto& m : moves)
        if (m.best) out.push_back(m.uci);
    return out;
}

std::vector<std::string> ProbeAnswer::best_san() const {
    std::vector<std::string> out;
    for (const auto& m : moves)
        if (m.best) out.push_back(m.san);
    return out;
}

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
    const MoveList best = tb.best_moves(p);
    for (Move m : legal_moves(p))
        a.moves.push_back({to_uci(parsed->to_original(m)), to_san(*parsed, m),
                           tb.probe(make_move(p, m)), contains(best, m)});
    a.stm = (p.side_to_move == Color::White) != parsed->flipped ? 'w' : 'b';
    return a;
}

ProbeAnswer probe_fen(const sized::SizedTablebase& tb, const std::string& fen) {
    ProbeAnswer a;
    a.fen = fen;
    a.size = tb.size();
    const auto parsed = sized::parse_fen(fen, tb.size());
    if (!parsed) {
        a.error = parsed.error();
        return a;
    }
    const sized::Position& p = *parsed;
    a.probe = tb.probe(p);
    const sized::MoveList best = tb.best_moves(p);
    for (sized::Move m : sized::legal_moves(p))
        a.moves.push_back({sized::to_uci(m), sized::to_san(p, m), tb.probe(sized::make_move(p, m)),
                           contains(best, m)});
    a.stm = p.side_to_move == Color::White ? 'w' : 'b';
    return a;
}

bool TablebaseVerification::passed() const {
    return consistency.errors == 0 &&
           (!krkopt || (krkopt->errors == 0 && krkopt->checked == reference::UniqueBlack)) &&
           (!gaviota || gaviota->disagreements == 0);
}

TablebaseVerification verify(const Tablebase& tb, const VerifyRequest& request) {
    TablebaseVerification v;
    auto start = Clock::now();
    v.consistency = check_consistency(tb);
    v.consistency_ms = ms_since(start);
    if (request.krkopt) {
        std::ifstream in(*request.krkopt);
        if (!in) {
            v.refusal =
                Refusal{fmt::format("cannot read '{}'", *request.krkopt), Refusal::Kind::Data};
            return v;
        }
        v.krkopt_file = *request.krkopt;
        v.krkopt = check_krkopt(tb, in);
    }
    if (request.gaviota) {
        start = Clock::now();
        try {
            v.gaviota = compare_with_gaviota(tb, *request.gaviota);
        } catch (const std::runtime_error& e) {
            v.refusal = Refusal{e.what(), Refusal::Kind::Data};
            return v;
        }
        v.gaviota_directory = *request.gaviota;
        v.gaviota_ms = ms_since(start);
    }
    return v;
}

SizedVerification verify(const sized::SizedTablebase& tb) {
    SizedVerification v;
    v.size = tb.size();
    const auto start = Clock::now();
    v.consistency = sized::check_consistency(tb);
    v.consistency_ms = ms_since(start);
    return v;
}

std::optional<Refusal> check_sized_verify(const VerifyRequest& request) {
    if (!request.gaviota && !request.krkopt) return std::nullopt;
    return Refusal{fmt::format("--{} checks the 8x8 table only (--size 8)",
                               request.gaviota ? "gaviota" : "krkopt")};
}

}  // namespace rookie
