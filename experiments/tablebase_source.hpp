#pragma once
// Where commands get the tablebase: the database if it holds one, else built in memory.

#include <filesystem>
#include <optional>
#include <string>

#include "domains/krk/policies.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie {

/// The stored tablebase of the database at `path`, or (when the file is missing or holds no
/// tablebase) one built in memory, saying so on stderr unless `quiet`. Throws
/// store::StoreError when the file is refused.
[[nodiscard]] Tablebase load_tablebase(const std::filesystem::path& path, bool quiet);

/// The same for an n x n board (n != 8): the stored table of that size, or one built in memory.
[[nodiscard]] sized::SizedTablebase load_sized_tablebase(const std::filesystem::path& path,
                                                         int size, bool quiet);

/// Runs `run(position, graph, tablebase)` on the n x n board (8: the 8x8 one; `position` a
/// default P, to name the board's type), its tablebase loaded as above and its game graph built,
/// and returns the hand-made strategy's exact mean against the random king there: the reference
/// an experiment on any board reports beside its own figures.
template <class Run>
double on_board(const std::filesystem::path& path, int size, bool quiet, const Run& run) {
    if (size == 8) {
        const Tablebase tb = load_tablebase(path, quiet);
        const PositionGraph g(tb);
        run(Position{}, g, tb);
        return evaluate_exact(g, krk::manual_policy(), Defender::Random, PolicySymmetry::Symmetric)
            .mean_white_moves;
    }
    const sized::SizedTablebase tb = load_sized_tablebase(path, size, quiet);
    const sized::SizedGraph g(tb);
    run(sized::Position{}, g, tb);
    return evaluate_exact(g, krk::sized_manual_policy(), Defender::Random,
                          PolicySymmetry::Symmetric)
        .mean_white_moves;
}

}  // namespace rookie
