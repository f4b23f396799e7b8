#pragma once
// The n x n board's naive move generator (the twin of tests/naive_movegen.hpp), written from the
// rules' definitions alone, without board/sized.hpp's generator: every destination square of the
// board is tried, paths are walked square by square, and a move is kept when the position after
// it is legal (kings apart, the side that moved not in check), with the rook's capture allowed.
// Template tests over both boards call naive_moves and naive_in_check the same way on each.

#include <vector>

#include "board/sized.hpp"

namespace rookie::testing {

/// Legal moves, sorted by (from, to).
std::vector<sized::Move> naive_moves(const sized::Position& p);

/// Is the side to move in check? Only black can be: the rook sees the black king along a file or
/// rank with every square between empty.
bool naive_in_check(const sized::Position& p);

}  // namespace rookie::testing
