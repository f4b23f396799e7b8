#pragma once
// The paper's KRK figures and the marks rookie counts games to, defined once: every report
// section, the demo's summary and the docs' tables read them here (REFERENCE figures:
// docs/reference.md).

#include <array>

namespace rookie::paper {

/// White moves against the random king, the paper's protocol (100 starts x 3).
inline constexpr double HandMade = 14.646;  // the hand-made strategy of 27 ordered r-actions
inline constexpr double Learned = 12.07;    // rQ-learning after 5,000 games
/// The best any policy can do against the random king (expectimax, exact over every start).
inline constexpr double Optimum = 5.708;
inline constexpr int LearnedGames = 5000;  // the games behind `Learned`

/// The marks "games to reach" counts: the paper's learned policy, then closer to the optimum.
inline constexpr std::array<double, 4> Marks = {Learned, 10.0, 9.0, 8.0};
/// A checkpoint reaches a mark when its greedy policy needs at most that many white moves and
/// draws from no more than this share of the starts.
inline constexpr double MarkMaxDraw = 0.001;

}  // namespace rookie::paper
