#pragma once
// The rule rookie adds to move generation: when a KRK game is drawn by its length.
//
// rookie counts a game from its start in white moves (white is the side with the rook): the
// game is drawn when white's 50th move does not mate, that is once black has replied to it.
// Mate on the 50th move counts; stalemate or the rook taken end the game earlier as draws
// anyway. The paper's protocol (tablebase/play.hpp), the episodes of the KRK learning domain
// (domains/krk/domain.hpp) and the tests all use this one limit. It is chess's fifty-move rule
// counted from a fresh start: K+R vs K has no pawns and its only capture ends the game, so no
// halfmove clock is needed.
//
// A position read from a FEN carries its own halfmove clock; chess draws it once that clock
// reaches FiftyMovePlies (as `rookie play` does).

namespace rookie {

inline constexpr int FiftyMoveLimit = 50;                  // white moves from the start
inline constexpr int FiftyMovePlies = 2 * FiftyMoveLimit;  // the same rule on the halfmove clock

}  // namespace rookie
