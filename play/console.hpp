#pragma once
// Console play (`rookie play`): a human against the engine, in a terminal or through a pipe, on
// the 8x8 board or an n x n one (3 <= n <= 16).
//
// One console, a template over the board (Console<Position> with the 8x8 tablebase and
// strategies, Console<sized::Position> with the n x n ones), instantiated for both in
// console.cpp. Every command works on every board: moves in SAN or coordinates, hint (the
// tablebase's best moves), explain (the r-state and the hand-made strategy's r-action), the
// judge of the human's move, new [FEN|random], undo, fen, pgn (board/pgn.hpp: an n x n game
// carries a Variant tag before its FEN).

#include <iosfwd>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "tablebase/board_types.hpp"

namespace rookie {

class StrategyContext;
class SizedStrategyContext;

struct DefenderChoice;

struct ConsoleOptions {
    bool human_white = true;  // --as white: attack against perfect defence; black: defend
    // --as white: `tablebase` (the perfect defence) or policy:NAME, a stored learned defender
    // (experiments/self_play.hpp), whose greedy choice replies.
    std::string defender = "tablebase";
    std::string strategy = "tablebase";  // the engine's strategy when it attacks
    std::string policy;
    std::string database;
    std::string fen;  // the start position; empty: random
    std::uint64_t seed = 1;
    bool ascii = false;
    int size = 8;  // the board's n (Console<Position> plays 8 only)
};

/// The strategies the console's engine plays with on a board (both contexts: experiments/
/// strategies.hpp).
template <class P>
using ConsoleContext =
    std::conditional_t<std::is_same_v<P, Position>, StrategyContext, SizedStrategyContext>;

/// A --defender the console cannot play: not stored, damaged, or of another board.
struct DefenderRefused : std::runtime_error {
    using std::runtime_error::runtime_error;
};

template <class P>
class Console {
  public:
    using Tablebase = typename BoardTypes<P>::Tablebase;
    using Context = ConsoleContext<P>;
    using Move = typename BoardTypes<P>::Move;

    /// Throws DefenderRefused when the defender is not stored, or is not of this board.
    Console(const ConsoleOptions& options, const Tablebase& tb, Context& ctx, std::ostream& out);
    ~Console();
    Console(const Console&) = delete;
    Console& operator=(const Console&) = delete;
    /// Reads commands and moves until `quit` or the end of input.
    void run(std::istream& in);

  private:
    bool command(const std::string& line);  // false on quit
    void undo();
    void hint();
    void explain();
    void human_move(const std::string& line);
    void judge(const P& p, Move move, int dtm_before);  // says how good the move was
    void new_game(const std::string& arg);
    void show();
    void draw_board(const P& p);
    void engine_moves();
    Move engine_move(const P& p);  // white's by the strategy, black's a perfect defence
    void play(Move m);
    std::string game_over() const;  // the reason, or empty
    bool human_to_move() const;
    void print_pgn();
    void print_help();

    ConsoleOptions o_;
    const Tablebase& tb_;
    Context& ctx_;
    std::ostream& out_;
    std::mt19937_64 rng_;
    std::unique_ptr<DefenderChoice> defender_;  // --defender policy:NAME's greedy choice
    P start_;
    std::vector<P> history_;  // positions after each move, the start first
    std::vector<Move> moves_;
};

extern template class Console<Position>;
extern template class Console<sized::Position>;

}  // namespace rookie
