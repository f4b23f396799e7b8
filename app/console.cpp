#include "app/console.hpp"

#include <iostream>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "board/index.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/random_position.hpp"
#include "board/rules.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/strategies.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t\r\n");
    return s.substr(a, b - a + 1);
}

}  // namespace

Console::Console(const ConsoleOptions& options, const Tablebase& tb, StrategyContext& ctx,
                 std::ostream& out)
    : o_(options), tb_(tb), ctx_(ctx), out_(out), rng_(options.seed) {}

bool Console::human_to_move() const {
    return (history_.back().side_to_move == Color::White) == o_.human_white;
}

std::string Console::game_over() const {
    const Position p = history_.back();
    if (!p.has_rook()) return "draw: the rook is lost (K vs K)";
    if (is_checkmate(p)) return p.side_to_move == Color::Black ? "white mates" : "black mates";
    if (is_stalemate(p)) return "draw: stalemate";
    if (p.halfmove_clock >= FiftyMovePlies) return "draw: the fifty-move rule";
    int repeats = 0;
    for (const Position& q : history_)
        repeats += q.side_to_move == p.side_to_move && q.white_king == p.white_king &&
                   q.white_rook == p.white_rook && q.black_king == p.black_king;
    if (repeats >= 3) return "draw: threefold repetition";
    return "";
}

void Console::show() {
    const Position p = history_.back();
    const std::string fen = to_fen(p);
    // The board from the FEN placement, rank 8 at the top.
    std::vector<std::string> rows(8);
    std::size_t i = 0;
    for (int r = 0; r < 8; ++r) {
        for (; i < fen.size() && fen[i] != '/' && fen[i] != ' '; ++i) {
            if (fen[i] >= '1' && fen[i] <= '8')
                rows[std::size_t(r)] += std::string(std::size_t(fen[i] - '0'), '.');
            else
                rows[std::size_t(r)] += fen[i];
        }
        ++i;
    }
    auto glyph = [&](char c) -> std::string {
        if (o_.ascii) return std::string(1, c);
        switch (c) {
            case 'K':
                return "\u2654";
            case 'R':
                return "\u2656";
            case 'k':
                return "\u265a";
            default:
                return "\u00b7";
        }
    };
    out_ << "\n";
    for (int r = 0; r < 8; ++r) {
        out_ << (8 - r) << " ";
        for (char c : rows[std::size_t(r)]) out_ << " " << glyph(c);
        out_ << "\n";
    }
    out_ << "   a b c d e f g h\n";
    const std::string over = game_over();
    if (!over.empty()) {
        out_ << "game over: " << over << "\n";
        return;
    }
    const Probe probe = tb_.probe(p);
    out_ << (p.side_to_move == Color::White ? "white" : "black") << " to move; " << describe(probe)
         << "\n";
}

void Console::new_game(const std::string& arg) {
    Position start;
    if (arg.empty() || arg == "random") {
        start = random_position(rng_, Color::White);
    } else {
        const auto parsed = parse_fen(arg);
        if (!parsed) {
            out_ << "bad FEN: " << parsed.error() << "\n";
            return;
        }
        if (!parsed->has_rook()) {
            out_ << "bad FEN: the console plays K+R vs K\n";
            return;
        }
        start = *parsed;
    }
    start_ = start;
    history_ = {start};
    moves_.clear();
    show();
    engine_moves();
}

void Console::play(Move m) {
    moves_.push_back(m);
    history_.push_back(make_move(history_.back(), m));
}

void Console::engine_moves() {
    while (game_over().empty() && !human_to_move()) {
        const Position p = history_.back();
        Move m;
        if (p.side_to_move == Color::Black) {
            const MoveList best = tb_.best_moves(p);  // perfect defence
            m = best[std::uniform_int_distribution<std::size_t>(0, best.size() - 1)(rng_)];
        } else {
            MoveDistribution dist;
            try {
                (*make_strategy(o_.strategy, ctx_))(p, dist);
            } catch (const std::exception& e) {
                out_ << e.what() << "; playing the manual strategy\n";
                o_.strategy = "manual";
                (*make_strategy("manual", ctx_))(p, dist);
            }
            m = dist.sample(rng_);
        }
        out_ << "rookie plays " << to_san(p, m) << "\n";
        play(m);
        show();
    }
}

void Console::print_pgn() {
    PgnGame g;
    g.event = "rookie play";
    g.white = o_.human_white ? "human" : "rookie " + o_.strategy;
    g.black = o_.human_white ? "rookie tablebase defence" : "human";
    const std::string over = game_over();
    g.result = over == "white mates" ? "1-0" : over.rfind("draw", 0) == 0 ? "1/2-1/2" : "*";
    g.start = start_;
    g.moves = moves_;
    out_ << to_pgn(g);
}

bool Console::command(const std::string& raw) {
    const std::string line = trim(raw);
    if (line.empty()) return true;
    const std::string word = line.substr(0, line.find(' '));
    const std::string arg = line.size() > word.size() ? trim(line.substr(word.size())) : "";
    if (word == "quit" || word == "exit") return false;
    if (word == "help")
        out_ << "moves in SAN (Kd2, Ra8+) or UCI (e1d2); commands: new [FEN|random], undo, hint, "
                "explain, fen, pgn, help, quit\n";
    else if (word == "new")
        new_game(arg);
    else if (word == "fen")
        out_ << to_fen(history_.back()) << "\n";
    else if (word == "pgn")
        print_pgn();
    else if (word == "undo")
        undo();
    else if (word == "hint")
        hint();
    else if (word == "explain")
        explain();
    else
        human_move(line);
    return true;
}

void Console::undo() {
    // Take back to the human's previous turn.
    std::size_t plies = 0;
    while (history_.size() > 1 && (plies == 0 || !human_to_move())) {
        history_.pop_back();
        moves_.pop_back();
        ++plies;
    }
    if (plies == 0) {
        out_ << "nothing to undo\n";
        return;
    }
    show();
    engine_moves();  // back at the start with rookie to move: it moves again
}

void Console::hint() {
    const Position p = history_.back();
    if (!game_over().empty()) {
        out_ << "the game is over\n";
        return;
    }
    std::string hint;
    for (Move m : tb_.best_moves(p)) hint += (hint.empty() ? "" : " ") + to_san(p, m);
    out_ << (p.side_to_move == Color::White ? "DTM-optimal: " : "longest resistance: ") << hint
         << "\n";
}

void Console::explain() {
    const Position p = history_.back();
    if (p.side_to_move != Color::White || !game_over().empty()) {
        out_ << "explain needs white to move\n";
        return;
    }
    const krk::Analysis a = krk::analyse(p);
    const krk::RState s = krk::rstate(p, a);
    const auto& manual = krk::raction_table()[std::size_t(krk::manual_choice(p, a, s))];
    out_ << "r-state: " << krk::describe_rstate(s) << "\n";
    out_ << "the hand-made strategy plays " << manual.name << ":";
    for (Move m : manual.instantiate(p, a)) out_ << " " << to_san(p, m);
    out_ << "\n";
}

void Console::human_move(const std::string& line) {
    const Position p = history_.back();
    if (!game_over().empty()) {
        out_ << "the game is over (" << game_over() << "); try new, undo or pgn\n";
        return;
    }
    if (!human_to_move()) {
        out_ << "it is rookie's move\n";
        return;
    }
    const auto move = parse_move(p, line);
    if (!move) {
        out_ << move.error() << " (help lists the commands)\n";
        return;
    }
    const Probe before = tb_.probe(p);
    play(*move);
    if (p.side_to_move == Color::White && before.dtm) judge(p, *move, *before.dtm);
    show();
    engine_moves();
}

void Console::judge(const Position& p, Move move, int dtm_before) {
    const Probe now = tb_.probe(history_.back());
    const std::string san = to_san(p, move);
    if (now.outcome == Outcome::Draw)
        out_ << san << " throws the win away\n";
    else if (*now.dtm + 1 == dtm_before)
        out_ << san << " is optimal\n";
    else
        out_ << san << " loses " << (*now.dtm + 1 - dtm_before) << " move(s): mate in "
             << *now.dtm + 1 << " instead of " << dtm_before << "\n";
}

void Console::run(std::istream& in) {
    new_game(o_.fen);
    if (history_.empty()) return;  // a bad --fen was reported
    std::string line;
    for (;;) {
        out_ << (history_.back().side_to_move == Color::White ? "white> " : "black> ")
             << std::flush;
        if (!std::getline(in, line)) break;
        if (!command(line)) break;
    }
    out_ << "\n";
}

}  // namespace rookie
