#pragma once
// Published KRK figures (docs/reference.md), printed beside rookie's own by `tablebase build` and
// `tablebase stats` so that a reader sees at once whether they agree.

#include <array>

namespace rookie::reference {

inline constexpr long LegalWhite = 175'168;
inline constexpr long LegalBlack = 223'944;
inline constexpr long UniqueWhite = 21'959;
inline constexpr long UniqueBlack = 28'056;
inline constexpr long Mated = 216;
inline constexpr long Stalemated = 68;
inline constexpr long Draws = 22'244;
inline constexpr long DrawClasses = 2'796;
inline constexpr int Longest = 16;
inline constexpr double MeanWhiteDtm = 9.8648;

// Placements by DTM, white to move (index 0 unused) and black to move.
inline constexpr std::array<long, 17> WhiteHistogram = {0,     1512,  4676,  3852,  1900,  4848,
                                                        8708,  11320, 17172, 20088, 19016, 20476,
                                                        21480, 17824, 16136, 5244,  916};
inline constexpr std::array<long, 17> BlackHistogram = {216,   624,   1948,  648,   1584,  3768,
                                                        4728,  5444,  11448, 13672, 15872, 22788,
                                                        28732, 33516, 36372, 17284, 3056};
// Black to move over the symmetry classes: the UCI krkopt class distribution.
inline constexpr std::array<long, 17> BlackClassHistogram = {
    27, 78, 246, 81, 198, 471, 592, 683, 1433, 1712, 1985, 2854, 3597, 4194, 4553, 2166, 390};

}  // namespace rookie::reference
