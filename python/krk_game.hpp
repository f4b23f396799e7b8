#pragma once
// KRK with two agents (docs/python.md, "Two agents"): the game the Python module's AEC
// environment (rookie.aec, PettingZoo's API) steps, white and black moving in turn, on every
// board from 3 x 3 to 16 x 16.
//
//   Agents   0 white (king and rook), 1 black (the lone king); white moves first.
//   White    the actions of KRK-v0 (krk_context.hpp): the 27 r-actions in the relational view
//            (one of the r-action's moves played at random, drawn as KRK-v0 draws it), or the
//            board view's 2 n^2 encoded moves.
//   Black    8 king steps, in both views: 0 north (up a rank), 1 north-east, 2 east,
//            3 south-east, 4 south, 5 south-west, 6 west, 7 north-west. A step onto the rook
//            takes it.
//   Views    relational: white the 26 relation bits of its position (relations/relations.hpp),
//            black the 10 bits of its own view (domains/krk/defender.hpp's black_relations());
//            board: the piece planes of KRK-v0 for both (krk_context.hpp's write_planes).
//            An agent observes the position it is to move in; otherwise the one it last
//            moved in (before black's first move, the start). So after white's last move
//            (mate, stalemate) white observes the position it moved from, as KRK-v0 does,
//            and after the rook is taken white keeps its last position.
//   Masks    the legal actions of the agent to move, while the game goes on; all zero
//            otherwise.
//   Endings  after white's move: mate (white +1) or stalemate (white -1); after black's:
//            the rook taken (white -1), or, with the rook on the board after black's reply to
//            white's FiftyMoveLimit-th move, the fifty-move rule (white -1, a truncation).
//            KRK-v0's rules and rewards (domains/krk/domain.hpp); black gets the negative.
//   Starts   drawn from the game's generator as KRK-v0 draws them (the same seed, the same
//            start), or given as a FEN: white to move, the rook on the board.
//
// The generator (std::mt19937_64) is seeded by seed() and drawn by reset() and by white's
// r-actions only: the same seed and the same actions give the same game.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "board/sized.hpp"
#include "rl/domain.hpp"

namespace rookie::python {

inline constexpr int WhiteAgent = 0;
inline constexpr int BlackAgent = 1;
inline constexpr int BlackActions = 8;

/// Black's king steps (file, rank) by action, as above.
inline constexpr std::array<std::array<int, 2>, BlackActions> KingSteps = {
    {{0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}}};

/// How a game ended; None while it goes on.
enum class Ending { None, Mate, Stalemate, RookTaken, FiftyMoves };

class KrkGame {
  public:
    /// A game on the size x size board (sized::MinSize..sized::MaxSize; throws
    /// std::invalid_argument otherwise), in the board view or the relational one. It is
    /// started from a drawn start, its generator seeded from the system.
    KrkGame(int size, bool board);

    [[nodiscard]] int size() const { return size_; }
    [[nodiscard]] bool board() const { return board_; }
    /// The number of actions of an agent: white 27 or 2 n^2, black 8.
    [[nodiscard]] int action_count(int agent) const;
    /// The shape of an agent's observation.
    [[nodiscard]] std::vector<long> obs_shape(int agent) const;
    [[nodiscard]] long obs_size(int agent) const;

    void seed(std::uint64_t seed) { rng_.seed(seed); }
    /// A new game from a start drawn from the generator.
    void reset();
    /// A new game from a FEN start; throws std::invalid_argument, naming what is wrong, for a
    /// bad one (nothing changes then).
    void reset_to(const std::string& fen);

    [[nodiscard]] int to_move() const { return pos_.side_to_move == Color::White ? 0 : 1; }
    [[nodiscard]] Ending ending() const { return ending_; }
    /// White's moves so far.
    [[nodiscard]] int white_moves() const { return moves_; }
    /// The agent's observation, obs_size(agent) bytes.
    void observe(int agent, std::uint8_t* out) const;
    /// The agent's mask, action_count(agent) bytes (all zero unless it is to move and the game
    /// goes on).
    void mask(int agent, std::uint8_t* out) const;
    /// The agent's r-state key: the relation bits of what it observes, as a number.
    [[nodiscard]] std::uint64_t key(int agent) const;
    /// Plays an action of the agent to move and returns white's reward (black's is its
    /// negative). Throws std::invalid_argument when the game is over or the action is not in
    /// the mask; nothing moves then.
    double step(int action);

    /// The FEN of the current position (its clocks count the moves played).
    [[nodiscard]] std::string render() const;

  private:
    void begin(const sized::Position& start);
    double step_white(int action);
    double step_black(int action);
    [[nodiscard]] const sized::Position& seen(int agent) const;

    int size_;
    bool board_;
    sized::Position pos_, white_seen_, black_seen_;
    int moves_ = 0;
    Ending ending_ = Ending::None;
    learn::Rng rng_;
};

[[nodiscard]] const char* to_string(Ending e);

}  // namespace rookie::python
