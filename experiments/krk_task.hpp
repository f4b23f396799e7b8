#pragma once
// KRK as a task: rQ-learning over the tabulated positions against a defender, the greedy
// policy judged exactly over all 175,168 starts against the random king.

#include <memory>

#include "experiments/task.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

class StrategyContext;

/// The task shares the context's tablebase and tables, which must outlive it.
[[nodiscard]] std::unique_ptr<Task> make_krk_task(const Environment& environment,
                                                  StrategyContext& krk);

/// KRK on an n x n board (environment.board_size != 8): learning on SizedKrkDomain, the greedy
/// policy judged exactly over every start of that board against the random king. The table
/// and graph must outlive the task.
[[nodiscard]] std::unique_ptr<Task> make_sized_krk_task(const Environment& environment,
                                                        const sized::SizedTablebase& tb,
                                                        const sized::SizedGraph& graph);

}  // namespace rookie
