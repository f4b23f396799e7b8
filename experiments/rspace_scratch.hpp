#pragma once
// The representation learned from scratch (`rookie rspace scratch`, issue 27's points 4 and 5):
// domains/krk/scratch.hpp's learner, with no hand-made relation, r-action or order, on the
// seeds asked for, its greedy policy evaluated exactly against the random king at each
// checkpoint (the tablebase judging only afterwards), and the final policies also played on
// other boards (`play_on`): a representation learned on one board, played on another.
//
// A policy that may hang the rook has a draw probability above 0; its mean counts the moves of
// the games that end in a draw too, so both are reported side by side.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/statistics.hpp"
#include "domains/krk/scratch.hpp"
#include "experiments/refusal.hpp"

namespace rookie {

struct ScratchOptions {
    std::filesystem::path database;
    int size = 8;                      // the board learned on
    std::vector<int> play_on;          // other boards the final policies are played on
    std::vector<std::uint64_t> seeds;  // the command's default: the evaluation seeds 101-110
    std::vector<long> games;           // checkpoints evaluated, ascending
    krk::ScratchSettings settings;
    unsigned threads = 0;  // runs side by side (0: one per core)
    bool quiet = false;
    std::string name;    // non-empty: the first seed's final policy stored under this name
    bool force = false;  // replace a stored policy of that name
};

/// An exact evaluation of one policy on one board.
struct ScratchFigure {
    double mean = 0;              // expected white moves (+inf: a start never ends)
    double draw_probability = 0;  // the mean over the starts
    long forced_draw_starts = 0;
};

struct ScratchRun {
    std::uint64_t seed = 0;
    std::vector<ScratchFigure> exact;      // per checkpoint, on the board learned on
    std::vector<long> leaves, splits;      // per checkpoint
    std::vector<ScratchFigure> played_on;  // per board of play_on, the final policy
    ScratchFigure against_optimal;         // the final policy, bare, against the optimal
                                           // defender on the board learned on
    std::vector<double> cpu_seconds;       // learning only, up to each checkpoint
};

struct ScratchReport {
    ScratchOptions options;
    std::vector<ScratchRun> runs;
    std::vector<SeedSummary> summary;            // per checkpoint: the means
    std::vector<SeedSummary> played_on_summary;  // per board of play_on
    std::vector<double> handmade_on;  // the hand-made strategy's exact mean on each board of
                                      // play_on (a reference, not learned)
    double handmade = 0;              // and on the board learned on
    krk::ScratchPolicy first;         // the first seed's final policy, to show what it learned
    double seconds = 0;
};

/// Runs the experiment. Refused (Usage) for a board outside 3..16, no seeds, checkpoints not
/// positive and ascending, or settings out of range; refused (Data) for a name already stored
/// without `force`, before anything is learned; throws store::StoreError when the database is
/// refused.
[[nodiscard]] std::optional<Refusal> learn_from_scratch(const ScratchOptions& o,
                                                        ScratchReport& out);

/// {"size", "play_on", "games", "seeds", "settings", "checkpoints": [per checkpoint {"games",
/// "mean", "lo", "hi", "seeds", "draw_probability", "leaves", "splits", "cpu_seconds": [each run's
/// learning CPU up to there]}], "against_optimal": {"forced_draw_starts": [per seed], "mean":
/// [per seed, over the other starts]}, "played_on": [per board {"size", "mean", "lo", "hi",
/// "seeds", "draw_probability", "handmade"}], "handmade", "tree": the first seed's [{"node",
/// "predicate"}] in node order, "seconds"}; a figure that is infinite is null.
[[nodiscard]] nlohmann::ordered_json scratch_json(const ScratchReport& r);
/// The report as `rookie rspace scratch` prints it.
[[nodiscard]] std::string scratch_text(const ScratchReport& r);

/// A representation as the JSON text the store keeps: {"nodes": [[node, predicate index],
/// ...], "values": [[leaf, value], ...]}, in key order.
[[nodiscard]] std::string representation_text(const krk::ScratchPolicy& p);
/// Its inverse; nullopt for text that is not one (not JSON, a key below 1, a predicate out of
/// the pool, a value that is not a number in [0, 50]).
[[nodiscard]] std::optional<krk::ScratchPolicy> parse_representation(const std::string& text);

/// A stored representation learned from scratch, by name (empty: the newest), with the board it
/// learned on. Throws std::runtime_error with a one-line reason when there is none, it was
/// learned over another pool, or its representation is damaged; store::StoreError when the file
/// is refused.
struct StoredScratch {
    std::string name;
    int size = 8;
    krk::ScratchPolicy policy;
};
[[nodiscard]] StoredScratch load_scratch(const std::filesystem::path& db, const std::string& name);

}  // namespace rookie
