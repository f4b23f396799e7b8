#pragma once
// The UCI engine (`rookie uci`): KRK with either colour owning the rook, and K vs K.
//
// The caller feeds input lines; `go` runs on a worker thread, so `isready`, `stop` and `quit`
// are answered while it works. Every line is written whole and flushed. `go infinite` and
// `go ponder` hold their single `bestmove` until `stop` or `ponderhit`. Anything the engine
// cannot play (other material, castling rights, a bad FEN, an illegal move in the list) is
// reported in an `info string`, and `go` then answers `bestmove 0000`.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <thread>

#include "board/fen.hpp"

namespace rookie {

class Tablebase;
class StrategyContext;
struct DefenderChoice;

class UciEngine {
  public:
    using Writer = std::function<void(const std::string& line)>;
    explicit UciEngine(Writer write);
    ~UciEngine();
    UciEngine(const UciEngine&) = delete;
    UciEngine& operator=(const UciEngine&) = delete;

    /// Handles one input line; false after `quit`.
    bool handle(std::string_view line);
    /// Stops and joins a running `go` (EOF on input means quit).
    void quit();

  private:
    void send(const std::string& line);
    void identify();  // the answer to `uci`: id, options, uciok
    void set_option(std::string_view args);
    void set_position(std::string_view args);
    void go(std::string_view args);
    void think(bool hold);
    std::string choose_move();  // the bestmove text; sends the info lines
    Move defender_move(const Tablebase& tb, const Position& p);  // black's, by the Defender
    Move strategy_move(const Tablebase& tb, const Position& p);  // white, by strategy_
    StrategyContext& strategy_context(const Tablebase& tb);      // made afresh when options change
    void finish_search();
    const Tablebase& tablebase();

    Writer write_;
    std::mutex out_mutex_;

    // Options.
    std::string strategy_ = "tablebase";
    std::string policy_;
    std::string shield_ = "progress";  // how Strategy=learned is kept from looping
    std::string database_;
    std::string defender_ = "tablebase";  // black: the longest resistance, or policy:NAME
    std::unique_ptr<DefenderChoice> defender_choice_;  // policy:NAME's greedy choice
    bool debug_ = false;

    // The position: nullopt with a reason when it cannot be played.
    std::optional<OrientedPosition> position_;
    std::string position_error_ = "no position set";

    std::unique_ptr<Tablebase> tablebase_;
    std::unique_ptr<StrategyContext> context_;
    std::string context_key_;  // the strategy, policy, shield and database it was set for
    std::mt19937_64 rng_{20261212};

    // The search worker.
    std::thread worker_;
    std::mutex search_mutex_;
    std::condition_variable released_;
    bool holding_ = false;  // infinite or ponder: bestmove waits for stop/ponderhit
    bool release_ = false;
};

}  // namespace rookie
