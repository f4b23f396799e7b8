#pragma once
// Where a policy learns or plays: the domain and its environment options. Stored one column
// each (docs/schema.md); parsed from the command line by the registry only.

#include <string>

#include "tablebase/evaluate.hpp"

namespace rookie {

enum class DomainId { Krk, Grid, Taxi };

struct Environment {
    DomainId domain = DomainId::Krk;
    Defender defender = Defender::Random;  // krk: black's play
    int board_size = 8;                    // krk: n of the n x n board
    int width = 0, height = 0;             // grid: its size
    std::string variant;                   // taxi: classic, augmented or modified
    bool flat = false;                     // grid, taxi: the primitive view (the baseline)

    /// What varies within the domain: "random" (KRK on 8x8), "random-5x5" (KRK on 5x5),
    /// "5x5" (a grid), "classic" (flat not included).
    [[nodiscard]] std::string label() const;
    [[nodiscard]] bool operator==(const Environment&) const = default;
};

}  // namespace rookie
