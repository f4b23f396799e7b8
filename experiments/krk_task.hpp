#pragma once
// KRK as a task, on the 8x8 board or an n x n one: rQ-learning over the tabulated positions
// (domains/krk/domain.hpp's table domain) against a defender, the greedy policy judged exactly
// over every start of the board against the random king. One task template over the board
// (krk_task.cpp); these make its two instantiations.

#include <memory>

#include "experiments/task.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

class StrategyContext;

/// KRK on 8x8. The task shares the context's tablebase and tables, which must outlive it.
[[nodiscard]] std::unique_ptr<Task> make_krk_task(const Environment& environment,
                                                  StrategyContext& krk);

/// KRK on an n x n board (environment.board_size != 8): the task tabulates the board's
/// r-states, r-actions and replies once (6x6: about 0.1 s; 10x10: about 3 s) and keeps them.
/// The tablebase and graph must outlive it.
[[nodiscard]] std::unique_ptr<Task> make_sized_krk_task(const Environment& environment,
                                                        const sized::SizedTablebase& tb,
                                                        const sized::SizedGraph& graph);

}  // namespace rookie
