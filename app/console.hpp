#pragma once
// Console play (`rookie play`): a human against the engine, in a terminal or through a pipe.

#include <iosfwd>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "board/pgn.hpp"
#include "board/position.hpp"

namespace rookie {

class Tablebase;
class StrategyContext;

struct ConsoleOptions {
    bool human_white = true;  // --as white: attack against perfect defence; black: defend
    std::string strategy = "tablebase";  // the engine's strategy when it attacks
    std::string policy;
    std::string database;
    std::string fen;  // the start position; empty: random
    std::uint64_t seed = 1;
    bool ascii = false;
};

class Console {
  public:
    Console(const ConsoleOptions& options, const Tablebase& tb, StrategyContext& ctx,
            std::ostream& out);
    /// Reads commands and moves until `quit` or the end of input.
    void run(std::istream& in);

  private:
    bool command(const std::string& line);  // false on quit
    void undo();
    void hint();
    void explain();
    void human_move(const std::string& line);
    void judge(const Position& p, Move move, int dtm_before);  // says how good the move was
    void new_game(const std::string& arg);
    void show();
    void engine_moves();
    void play(Move m);
    std::string game_over() const;  // the reason, or empty
    bool human_to_move() const;
    void print_pgn();

    ConsoleOptions o_;
    const Tablebase& tb_;
    StrategyContext& ctx_;
    std::ostream& out_;
    std::mt19937_64 rng_;
    Position start_;
    std::vector<Position> history_;  // positions after each move, the start first
    std::vector<Move> moves_;
};

}  // namespace rookie
