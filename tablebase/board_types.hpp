#pragma once
// What goes with each board, for code written once over the position type (the played-games
// protocol, the KRK tables and domain, the strategies, the console, the tests): its move and
// move list, a policy and the distribution it fills, its solved table, its game graph, and how
// a uniformly random start is drawn. Both tables and both graphs answer size() (8 on 8x8).

#include <random>

#include "board/position.hpp"
#include "board/random_position.hpp"
#include "board/sized.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/policy.hpp"
#include "tablebase/sized_graph.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie {

template <class P>
struct BoardTypes;

template <>
struct BoardTypes<Position> {
    using Move = rookie::Move;
    using MoveList = rookie::MoveList;
    using Distribution = MoveDistribution;
    using Policy = MovePolicy;
    using Tablebase = rookie::Tablebase;
    using Graph = PositionGraph;
    static Position random_start(std::mt19937_64& rng, int /*size: 8*/) {
        return random_position(rng, Color::White);
    }
};

template <>
struct BoardTypes<sized::Position> {
    using Move = sized::Move;
    using MoveList = sized::MoveList;
    using Distribution = SizedMoveDistribution;
    using Policy = SizedMovePolicy;
    using Tablebase = sized::SizedTablebase;
    using Graph = sized::SizedGraph;
    static sized::Position random_start(std::mt19937_64& rng, int size) {
        return sized::random_position(rng, size, Color::White);
    }
};

}  // namespace rookie
