#pragma once
// KRK as a task: rQ-learning over the tabulated positions against a defender, the greedy
// policy judged exactly over all 175,168 starts against the random king.

#include <memory>

#include "experiments/task.hpp"

namespace rookie {

class StrategyContext;

/// The task shares the context's tablebase and tables, which must outlive it.
[[nodiscard]] std::unique_ptr<Task> make_krk_task(const Environment& environment,
                                                  StrategyContext& krk);

}  // namespace rookie
