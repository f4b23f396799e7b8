#include "tablebase/gaviota.hpp"

#include <filesystem>
#include <stdexcept>

#include <gtb-probe.h>

namespace rookie {

namespace {

// Gaviota's library keeps global state; one initialisation per process and directory.
class GaviotaSession {
  public:
    explicit GaviotaSession(const std::string& directory) {
        paths_ = tbpaths_init();
        paths_ = tbpaths_add(paths_, directory.c_str());
        tb_init(0, tb_CP4, paths_);
        tbcache_init(4 * 1024 * 1024, 0);
        tbstats_reset();
        if (!(tb_availability() & 1)) {
            close();
            throw std::runtime_error("no Gaviota 3-piece tables in " + directory);
        }
    }
    ~GaviotaSession() { close(); }
    GaviotaSession(const GaviotaSession&) = delete;
    GaviotaSession& operator=(const GaviotaSession&) = delete;

    // Gaviota's verdict in rookie's terms; nullopt if it calls the position illegal.
    std::optional<Probe> probe(const Position& p) const {
        const unsigned white_squares[] = {unsigned(index(p.white_king)),
                                          unsigned(index(p.white_rook)), tb_NOSQUARE};
        const unsigned black_squares[] = {unsigned(index(p.black_king)), tb_NOSQUARE};
        const unsigned char white_pieces[] = {tb_KING, tb_ROOK, tb_NOPIECE};
        const unsigned char black_pieces[] = {tb_KING, tb_NOPIECE};
        const bool white = p.side_to_move == Color::White;
        unsigned info = 0, plies = 0;
        const int ok =
            tb_probe_hard(white ? tb_WHITE_TO_MOVE : tb_BLACK_TO_MOVE, tb_NOSQUARE, tb_NOCASTLE,
                          white_squares, black_squares, white_pieces, black_pieces, &info, &plies);
        if (!ok || info == tb_FORBID) return std::nullopt;
        if (info == tb_DRAW) return Probe{Outcome::Draw, std::nullopt};
        if (info == tb_WMATE) {
            // Plies to mate in white moves: white to move (p + 1) / 2, black to move p / 2;
            // black to move and mated in 0 plies is checkmate now.
            if (!white && plies == 0) return Probe{Outcome::Mated, 0};
            const int moves = static_cast<int>(white ? (plies + 1) / 2 : plies / 2);
            return Probe{Outcome::Win, moves};
        }
        return std::nullopt;  // "black mates" cannot happen in KRK: reported as a disagreement
    }

  private:
    void close() {
        if (!paths_) return;
        tbcache_done();
        tb_done();
        paths_ = tbpaths_done(paths_);
        paths_ = nullptr;
    }
    const char** paths_ = nullptr;
};

}  // namespace

GaviotaComparison compare_with_gaviota(const Tablebase& tb, const std::string& directory,
                                       std::size_t keep) {
    if (!std::filesystem::is_directory(directory))
        throw std::runtime_error("Gaviota directory '" + directory + "' does not exist");
    GaviotaSession session(directory);
    GaviotaComparison out;
    for (std::uint32_t i = 0; i < IndexSize; ++i) {
        if (tb.value(i) == IllegalValue) continue;
        const Position p = position_from_index(i);
        const Probe ours = tb.probe(p);
        const auto theirs = session.probe(p);
        ++out.compared;
        const bool same = theirs && theirs->outcome == ours.outcome && theirs->dtm == ours.dtm;
        if (same) continue;
        ++out.disagreements;
        if (out.first.size() < keep)
            out.first.push_back(
                {i, describe(ours), theirs ? describe(*theirs) : "illegal or unknown"});
    }
    return out;
}

}  // namespace rookie
