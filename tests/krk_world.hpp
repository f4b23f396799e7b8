#pragma once
// The 8x8 board as the KRK tests need it, built once per test program: the tablebase, its
// game graph, the r-space tables and the hand-made strategy's proof.

#include "domains/krk/shield.hpp"
#include "domains/krk/tables.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie::testing {

struct KrkWorld {
    Tablebase tb = build_tablebase();
    PositionGraph graph{tb};
    krk::KrkTables tables{graph, tb};
    krk::Certificate certificate{tables};
};

inline const KrkWorld& world() {
    static const KrkWorld w;
    return w;
}

}  // namespace rookie::testing
