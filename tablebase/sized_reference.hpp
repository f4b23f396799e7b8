#pragma once
// Published figures for KRK on n x n boards (docs/reference.md), printed beside rookie's own by
// `tablebase build|stats --size N` and held by the tests.
//
//  - OEIS A225552: the longest KRK mate in white moves, n = 3..17.
//  - OEIS A358339 (Natalia L. Skirrow, 2022): positions of both sides to move, up to the 8
//    symmetries, by distance to mate in plies, for n = 3..11. What is here is the entry's table
//    as it shows it, plies 0..11 for each n (the whole row for n = 3, whose longest mate is 6
//    plies); the entry's b-file was not available offline, so the longer plies of n >= 4 are
//    not checked against it. For n = 8 at 11 plies the table shows 1,097, where rookie counts
//    1,091 white-to-move classes of DTM 6, both with this solver and with the 8x8 tablebase
//    that tests hold equal to Gaviota's position by position (8,708 placements: 1,086 classes
//    of 8 and 5 of 4, the three pieces on a diagonal); that entry is left out here.
//  - REFERENCE.md's independent solver: the counts for n = 4..8 and 16.

#include <array>
#include <optional>
#include <vector>

namespace rookie::sized::reference {

/// A225552(n) for n = 3..17.
inline constexpr std::array<int, 15> LongestMate = {3,  7,  10, 12, 14, 16, 18, 21,
                                                    23, 25, 28, 30, 33, 35, 38};
inline constexpr int LongestMateFirst = 3;

[[nodiscard]] inline std::optional<int> longest_mate(int n) {
    if (n < LongestMateFirst || n >= LongestMateFirst + int(LongestMate.size()))
        return std::nullopt;
    return LongestMate[static_cast<std::size_t>(n - LongestMateFirst)];
}

/// A358339 row n (n = 3..11) as far as the entry's table shows it.
[[nodiscard]] inline std::vector<long> ply_classes(int n) {
    static const std::array<std::vector<long>, 9> rows = {{
        {2, 4, 3, 5, 9, 5, 4},
        {5, 15, 10, 51, 30, 40, 26, 30, 31, 22, 65, 7},
        {9, 36, 21, 122, 59, 97, 39, 87, 79, 174, 178, 180},
        {14, 70, 36, 231, 101, 181, 53, 134, 116, 310, 262, 492},
        {20, 120, 55, 384, 165, 311, 67, 184, 156, 449, 365, 795},
        {27, 189, 78, 587, 246, 484, 81, 238, 198, 607, 471},  // see above
        {35, 280, 105, 846, 356, 725, 95, 296, 246, 787, 593, 1434},
        {44, 396, 136, 1167, 487, 1023, 109, 358, 298, 989, 730, 1824},
        {54, 540, 171, 1556, 655, 1411, 123, 424, 354, 1213, 884, 2260},
    }};
    if (n < 3 || n > 11) return {};
    return rows[static_cast<std::size_t>(n - 3)];
}

/// REFERENCE.md's row for n: legal white / black to move, mated, stalemated, draws (black to
/// move), longest mate, mean DTM with white to move.
struct Counts {
    int size;
    long legal_white, legal_black, mated, stalemated, draws;
    int longest;
    double mean_white_dtm;
};

inline constexpr std::array<Counts, 6> IndependentCounts = {{
    {4, 1'312, 2'184, 40, 36, 612, 7, 3.1098},
    {5, 7'040, 10'488, 72, 44, 2'204, 10, 4.8472},
    {6, 25'440, 35'360, 112, 52, 5'652, 12, 6.6503},
    {7, 72'380, 95'880, 160, 60, 11'940, 14, 8.2628},
    {8, 175'168, 223'944, 216, 68, 22'244, 16, 9.8648},
    {16, 14'241'920, 16'108'680, 952, 132, 453'732, 35, 21.2705},
}};

[[nodiscard]] inline std::optional<Counts> independent_counts(int n) {
    for (const Counts& c : IndependentCounts)
        if (c.size == n) return c;
    return std::nullopt;
}

}  // namespace rookie::sized::reference
