#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "base/child_process.hpp"
#include "bench/stockfish.hpp"
#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/rules.hpp"
#include "ractions/ractions.hpp"
#include "relations/relations.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/retrograde.hpp"
#include "tests/random_positions.hpp"
#include "tests/skip.hpp"
#include "tests/temp_dir.hpp"

using namespace rookie;
using namespace std::chrono_literals;

namespace {

const Tablebase& solved() {
    static const Tablebase tb = build_tablebase();
    return tb;
}

// A UCI engine process and the lines it writes.
class Engine {
  public:
    explicit Engine(std::vector<std::string> argv) : p_(std::move(argv)) {}
    void send(const std::string& line) { REQUIRE(p_.write_line(line)); }
    // Sends `line`, then reads until its answer (see `until`).
    std::string ask(const std::string& line, const std::string& prefix) {
        send(line);
        return until(prefix);
    }
    // Sets up a position (`position`'s arguments: "fen ..." and any moves) and starts a search.
    void search(const std::string& position, const std::string& go = "go") {
        send("position " + position);
        send(go);
    }
    // Lines until one starts with `prefix` (returned); all lines seen are kept.
    std::string until(const std::string& prefix, std::chrono::milliseconds timeout = 10s) {
        for (;;) {
            const auto line = p_.read_line(timeout);
            if (!line) FAIL("no '" << prefix << "' from the engine");
            seen.push_back(*line);
            if (line->rfind(prefix, 0) == 0) return *line;
        }
    }
    // No line starting with `prefix` within `quiet` (other lines are kept).
    bool none_of(const std::string& prefix, std::chrono::milliseconds quiet) {
        const auto deadline = std::chrono::steady_clock::now() + quiet;
        for (;;) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return true;
            const auto line = p_.read_line(left);
            if (!line) return true;
            seen.push_back(*line);
            if (line->rfind(prefix, 0) == 0) return false;
        }
    }
    int wait() { return p_.wait(); }
    std::vector<std::string> seen;

  private:
    ChildProcess p_;
};

Engine rookie_uci() {
    return Engine({ROOKIE_BINARY_PATH, "uci"});
}

std::string bestmove_of(const std::string& line) {
    return line.substr(9, line.find(' ', 9) - 9);
}

}  // namespace

TEST_CASE("uci: handshake, options and isready", "[uci]") {
    Engine e = rookie_uci();
    e.ask("uci", "uciok");
    bool strategy = false, policy = false, shield = false, database = false, hash = false,
         threads = false, overhead = false, defender = false;
    for (const auto& l : e.seen) {
        strategy |= l ==
                    "option name Strategy type combo default tablebase var tablebase var manual "
                    "var learned var scratch var random";
        policy |= l.rfind("option name Policy type string", 0) == 0;
        shield |= l ==
                  "option name Shield type combo default progress var progress var budget "
                  "var none";
        database |= l.rfind("option name Database type string", 0) == 0;
        defender |= l == "option name Defender type string default tablebase";
        hash |= l.rfind("option name Hash type spin", 0) == 0;
        threads |= l.rfind("option name Threads type spin", 0) == 0;
        overhead |= l.rfind("option name Move Overhead type spin", 0) == 0;
    }
    REQUIRE((strategy && policy && shield && database && hash && threads && overhead && defender));
    REQUIRE(e.seen.front().rfind("id name rookie", 0) == 0);
    e.ask("isready", "readyok");
    e.send("quit");
    REQUIRE(e.wait() == 0);
}

TEST_CASE("uci: go answers with mate scores from either side, and one bestmove each", "[uci]") {
    Engine e = rookie_uci();
    e.ask("uci", "uciok");
    e.search("fen 8/8/8/8/8/2k5/1R6/K7 w - - 0 1",
             "go wtime 1000 btime 1000 winc 10 binc 10 movestogo 20");
    REQUIRE_THAT(e.until("info depth 1"), Catch::StartsWith("info depth 1 score mate 16 pv "));
    const std::string best = bestmove_of(e.until("bestmove"));
    const Position p = parse_fen("8/8/8/8/8/2k5/1R6/K7 w - - 0 1").value();
    REQUIRE(solved().best_moves(p).contains(parse_uci_move(p, best).value()));
    // Black owns the rook and is to move: the engine is the attacker, colours flipped back.
    e.search("fen r3k3/8/8/8/4K3/8/8/8 b - - 0 1", "go depth 1");
    REQUIRE_THAT(e.until("info depth 1"), Catch::StartsWith("info depth 1 score mate 14 pv "));
    const std::string flipped = bestmove_of(e.until("bestmove"));
    REQUIRE(parse_fen_oriented("r3k3/8/8/8/4K3/8/8/8 b - - 0 1")->position.side_to_move ==
            Color::White);
    REQUIRE((flipped[0] == 'a' || flipped[0] == 'e'));  // a rook (a8) or king (e8) move
    // The defender resists: a negative mate score.
    e.search("fen 8/8/8/8/8/2k5/1R6/K7 w - - 0 1 moves a1b1", "go movetime 50");
    REQUIRE_THAT(e.until("info depth 1"), Catch::StartsWith("info depth 1 score mate -15"));
    e.until("bestmove");
    // Mate and stalemate at the root, K vs K.
    e.search("fen k6R/8/1K6/8/8/8/8/8 b - - 0 1");
    REQUIRE(e.until("info depth 0") == "info depth 0 score mate 0");
    REQUIRE(e.until("bestmove") == "bestmove 0000");
    e.search("fen k7/8/K7/8/8/8/8/1R6 b - - 0 1");
    REQUIRE(e.until("info depth 0") == "info depth 0 score cp 0");
    REQUIRE(e.until("bestmove") == "bestmove 0000");
    e.search("fen 8/8/8/4k3/8/8/8/4K3 w - - 0 1 moves", "go nodes 1000 depth 3 mate 2");
    REQUIRE_THAT(e.until("info depth 1"), Catch::StartsWith("info depth 1 score cp 0"));
    e.until("bestmove");
    e.send("quit");
    REQUIRE(e.wait() == 0);
}

TEST_CASE(
    "uci: go infinite holds bestmove until stop, isready answered meanwhile, a stray stop ignored",
    "[uci]") {
    Engine e = rookie_uci();
    e.search("fen 8/8/8/4k3/8/8/8/R3K3 w - - 0 1", "go infinite");
    e.ask("isready", "readyok");
    REQUIRE(e.none_of("bestmove", 300ms));
    e.ask("stop", "bestmove");
    e.send("stop");  // stray
    e.ask("isready", "readyok");
    int bestmoves = 0;
    for (const auto& l : e.seen) bestmoves += l.rfind("bestmove", 0) == 0;
    REQUIRE(bestmoves == 1);
    // ponder, then ponderhit.
    e.send("go ponder");
    REQUIRE(e.none_of("bestmove", 200ms));
    e.ask("ponderhit", "bestmove");
    // quit while thinking.
    e.send("go infinite");
    e.send("quit");
    REQUIRE(e.wait() == 0);
}

TEST_CASE("uci: bad input gets info string and bestmove 0000, never silence", "[uci]") {
    Engine e = rookie_uci();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"position startpos", "not a KRK position"},
        {"position fen garbage", "FEN has 1 fields"},
        {"position fen 8/8/8/4k3/8/8/4p3/R3K3 w - - 0 1", "not a KRK position: 'p' on e2"},
        {"position fen 8/8/8/4k3/8/8/8/R3K3 w Q - 0 1", "castling rights 'Q'"},
        {"position fen 8/8/8/4k3/8/8/8/R3K3 w - - 0 1 moves e1e3", "illegal move 'e1e3'"},
        {"position fen 8/8/8/4k3/8/8/8/R3K3 w - - 0 1 moves e1", "not UCI notation"},
    };
    for (const auto& [cmd, reason] : cases) {
        INFO(cmd);
        e.send(cmd);
        REQUIRE_THAT(e.ask("go", "info string"), Catch::Contains(reason));
        REQUIRE(e.until("bestmove") == "bestmove 0000");
    }
    // Garbage, then a valid position: the engine recovers. \r and extra spaces are fine.
    e.send("  position   fen   8/8/8/8/8/2k5/1R6/K7   w  -  -   \r");
    REQUIRE_THAT(e.ask("go\r", "info depth 1"), Catch::Contains("score mate 16"));
    e.until("bestmove");
    REQUIRE_THAT(e.ask("frobnicate", "info string"),
                 Catch::Contains("unknown command 'frobnicate'"));
    REQUIRE_THAT(e.ask("setoption name Strategy value nonsense", "info string"),
                 Catch::Contains("Strategy must be"));
    REQUIRE_THAT(e.ask("setoption name Shield value sometimes", "info string"),
                 Catch::Contains("Shield must be progress, budget or none, not 'sometimes'"));
    e.send("setoption name strategy value MANUAL");  // names and values case-insensitive
    e.search("fen 8/8/8/8/8/2k5/1R6/K7 w - - 0 1");
    REQUIRE_THAT(e.until("info string rstate"), Catch::Contains("raction "));
    e.until("bestmove");
    e.send("setoption name Strategy value learned");
    e.send("setoption name Database value /nonexistent/none.db");
    REQUIRE_THAT(e.ask("go", "info string"), Catch::Contains("playing the manual strategy"));
    e.until("bestmove");
    e.send("quit");
    REQUIRE(e.wait() == 0);
}

TEST_CASE("uci: EOF on input means quit", "[uci]") {
    Engine e = rookie_uci();
    e.ask("isready", "readyok");
    REQUIRE(e.wait() == 0);  // closes stdin and waits
}

namespace {

// Plays a game: `white` and `black` are UCI engines; returns white's moves until mate, or -1.
int play(Engine& white, Engine& black, const std::string& fen, const std::string& go_black) {
    Position p = parse_fen(fen).value();
    std::string moves;
    for (int white_moves = 1; white_moves <= 60; ++white_moves) {
        white.search("fen " + fen + (moves.empty() ? "" : " moves" + moves), "go movetime 10");
        // The first move of a learned strategy tabulates every position (slow under a
        // sanitizer).
        const std::string w = bestmove_of(white.until("bestmove", 120s));
        p = make_move(p, parse_uci_move(p, w).value());
        moves += " " + w;
        if (legal_moves(p).empty()) return in_check(p) ? white_moves : -1;
        black.search("fen " + fen + " moves" + moves, go_black);
        const std::string b = bestmove_of(black.until("bestmove"));
        p = make_move(p, parse_uci_move(p, b).value());
        moves += " " + b;
        if (!p.has_rook()) return -1;
    }
    return -1;
}

}  // namespace

TEST_CASE("uci: the tablebase strategy mates in exactly DTM against rookie's own defence",
          "[uci]") {
    Engine white = rookie_uci(), black = rookie_uci();
    for (const Position& start : testing::random_positions(77, 40)) {
        if (start.side_to_move != Color::White) continue;
        const std::string fen = to_fen(start);
        INFO(fen);
        REQUIRE(play(white, black, fen, "go movetime 10") == *solved().probe(start).dtm);
    }
}

namespace {

// The hand-made strategy's worst case against any defender (rookie eval --strategy manual
// --defender optimal): the shield's proof caps every learned game below it.
constexpr int ManualWorstCase = 33;

// The policy `rookie train --episodes 5000` learns, into a fresh database: one checkpoint at
// the end (the Q-table does not depend on how often it checkpoints, and the evaluations at
// checkpoints are not needed here).
std::string trained_policy(const rookie::testing::TempDir& dir, const std::string& seed) {
    const std::string db = (dir / "p.db").string();
    REQUIRE(run_program({ROOKIE_BINARY_PATH, "train", "--episodes", "5000", "--seed", seed,
                         "--checkpoint-every", "5000", "--quiet", "--name", "p", "--db", db})
                .exit_code == 0);
    return db;
}

void play_learned(Engine& e, const std::string& db, const std::string& shield) {
    e.send("setoption name Strategy value learned");
    e.send("setoption name Database value " + db);
    e.send("setoption name Policy value p");
    e.send("setoption name Shield value " + shield);
}

}  // namespace

TEST_CASE(
    "uci: the shielded learned strategy mates within the fifty-move rule against rookie's "
    "own tablebase defence",
    "[uci]") {
    rookie::testing::TempDir dir;
    const std::string db = trained_policy(dir, "5");
    for (const std::string shield : {"progress", "budget"}) {
        Engine white = rookie_uci(), black = rookie_uci();
        play_learned(white, db, shield);
        for (const Position& start : testing::random_positions(78, 40)) {
            if (start.side_to_move != Color::White) continue;
            const std::string fen = to_fen(start);
            INFO(shield << " " << fen);
            const int n = play(white, black, fen, "go movetime 10");
            REQUIRE(n > 0);
            REQUIRE(n <= ManualWorstCase);
            REQUIRE(n <= FiftyMoveLimit);
        }
        // It says what the shield did, move by move.
        bool says = false;
        for (const auto& l : white.seen) says |= l.find(" shield " + shield + " bound ") != l.npos;
        REQUIRE(says);
    }
}

TEST_CASE(
    "uci: against Stockfish as the defender tablebase mates within DTM, manual and the shielded "
    "learned strategy within the fifty-move rule",
    "[uci][oracle]") {
    if (!stockfish_available())
        testing::skip_test(std::string(StockfishPath) +
                           " is not installed (make deps installs it)");
    Engine stockfish({StockfishPath});
    stockfish.ask("uci", "uciok");
    rookie::testing::TempDir dir;
    const std::string db = trained_policy(dir, "6");
    for (const std::string strategy : {"tablebase", "manual", "learned", "learned budget"}) {
        Engine white = rookie_uci();
        if (strategy.starts_with("learned"))
            play_learned(white, db, strategy == "learned" ? "progress" : "budget");
        else
            white.send("setoption name Strategy value " + strategy);
        int games = 0;
        for (const Position& start : testing::random_positions(99, 40)) {
            if (start.side_to_move != Color::White) continue;
            const std::string fen = to_fen(start);
            INFO(strategy << " " << fen);
            const int n = play(white, stockfish, fen, "go depth 6");
            REQUIRE(n > 0);  // mate within the 60 moves play() allows
            if (strategy == "tablebase") REQUIRE(n <= *solved().probe(start).dtm);
            if (strategy != "tablebase") REQUIRE(n <= FiftyMoveLimit);
            if (strategy.starts_with("learned")) REQUIRE(n <= ManualWorstCase);
            ++games;
        }
        REQUIRE(games == 20);
    }
}

// The r-action named by the engine's "info string rstate ... raction NAME" line.
std::string raction_of(const std::string& info) {
    const auto at = info.find(" raction ");
    REQUIRE(at != std::string::npos);
    const auto begin = at + 9;
    return info.substr(begin, info.find(' ', begin) - begin);
}

TEST_CASE("uci: a learned defender plays black when the Defender option names it", "[uci]") {
    rookie::testing::TempDir dir;
    const std::string db = (dir / "d.db").string();
    REQUIRE(run_program({ROOKIE_BINARY_PATH, "train", "--self-play", "--episodes", "500",
                         "--method", "qlambda", "--quiet", "--name", "sp", "--db", db})
                .exit_code == 0);
    Engine e = rookie_uci();
    e.send("setoption name Database value " + db);
    e.send("setoption name Defender value policy:sp-black");
    e.search("fen 8/8/8/4k3/8/8/8/R3K3 b - - 0 1");
    CHECK_THAT(e.until("info string defender", 120s),
               Catch::StartsWith("info string defender sp-black: "));
    const std::string move = e.until("bestmove");
    CHECK(move != "bestmove 0000");
    // A defender that is not stored is said so, and the tablebase defends.
    e.send("setoption name Defender value policy:nobody");
    e.search("fen 8/8/8/4k3/8/8/8/R3K3 b - - 0 1");
    CHECK_THAT(e.until("info string"), Catch::Contains("no defender 'nobody'"));
    CHECK(e.until("bestmove") != "bestmove 0000");
    e.send("quit");
    REQUIRE(e.wait() == 0);
}

TEST_CASE("uci: a new game reads the policy afresh, and a game in play keeps its own", "[uci]") {
    rookie::testing::TempDir dir;
    const std::string db = trained_policy(dir, "5");
    const std::string fen = "8/8/8/4k3/8/8/8/R3K3 w - - 0 1";
    const krk::RState s = krk::rstate(parse_fen(fen).value());
    // Rewrites policy p's Q-values: none (every r-state unvisited: the first offered r-action),
    // or in the r-state of `fen` every r-action but `avoid` valued by its index.
    auto rewrite = [&](std::optional<int> avoid) {
        auto w = store::open_for_writing(db);
        auto stored = store::load_policy(w, "p", "krk");
        REQUIRE(stored.has_value());
        std::vector<store::QRow> q;
        if (avoid)
            for (int a = 0; a < krk::RActionCount; ++a)
                q.push_back({s, a, a == *avoid ? -1.0 : double(a), 1});
        store::save_policy(w, stored->info, q, {}, stored->model);
    };
    auto index_of = [](const std::string& name) {
        for (std::size_t i = 0; i < krk::raction_table().size(); ++i)
            if (krk::raction_table()[i].name == name) return int(i);
        FAIL("no r-action " << name);
        return -1;
    };
    rewrite(std::nullopt);
    Engine e = rookie_uci();
    play_learned(e, db, "none");
    e.search("fen " + fen);
    // The first move tabulates every position (slow under a sanitizer).
    const std::string first = raction_of(e.until("info string rstate", 120s));
    e.until("bestmove");
    // Rewritten while the game goes on: the game keeps the policy it started with.
    rewrite(index_of(first));
    e.search("fen " + fen);
    CHECK(raction_of(e.until("info string rstate")) == first);
    e.until("bestmove");
    // A new game reads it again.
    e.send("ucinewgame");
    e.search("fen " + fen);
    const std::string second = raction_of(e.until("info string rstate"));
    e.until("bestmove");
    CHECK(second != first);
    CHECK(second != "any_move");
    e.send("quit");
    REQUIRE(e.wait() == 0);
    for (const std::string& line : e.seen) REQUIRE_THAT(line, !Catch::Contains("manual strategy"));
}

TEST_CASE("polyglot drives a whole game to its own 1-0 {White mates}", "[uci][oracle]") {
    const std::string polyglot = "/usr/games/polyglot";
    if (access(polyglot.c_str(), X_OK) != 0)
        testing::skip_test(polyglot + " is not installed (make deps installs it)");
    Engine pg({polyglot, "-noini", "-ec", std::string(ROOKIE_BINARY_PATH) + " uci"});
    pg.send("xboard");
    pg.ask("protover 2", "feature done=1");
    const std::string fen = "8/8/8/4k3/8/8/8/R3K3 w - - 0 1";
    Position p = parse_fen(fen).value();
    pg.send("new");
    pg.send("force");
    pg.send("setboard " + fen);
    pg.send("go");
    for (int white_moves = 1; white_moves <= 20; ++white_moves) {
        const std::string line = pg.until("move ");
        p = make_move(p, parse_uci_move(p, line.substr(5)).value());
        if (legal_moves(p).empty()) {
            REQUIRE(is_checkmate(p));
            REQUIRE(pg.until("1-0") == "1-0 {White mates}");
            REQUIRE(white_moves == *solved().probe(parse_fen(fen).value()).dtm);
            pg.send("quit");
            return;
        }
        const Move reply = solved().best_moves(p)[0];
        p = make_move(p, reply);
        pg.send("usermove " + to_uci(reply));
    }
    FAIL("no mate within 20 moves");
}
