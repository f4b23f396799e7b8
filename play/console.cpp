#include "play/console.hpp"

#include <iostream>
#include <type_traits>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/pgn.hpp"
#include "board/random_position.hpp"
#include "board/rules.hpp"
#include "board/sized_notation.hpp"
#include "experiments/self_play.hpp"
#include "experiments/strategies.hpp"
#include "ractions/ractions.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie {

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t\r\n");
    return s.substr(a, b - a + 1);
}

template <class P>
inline constexpr bool IsSized = std::is_same_v<P, sized::Position>;

// What differs between the boards: a random start, the FEN reader, a white move distribution.
template <class P>
P random_start(std::mt19937_64& rng, int size) {
    if constexpr (IsSized<P>)
        return sized::random_position(rng, size, Color::White);
    else
        return random_position(rng, Color::White);
}

template <class P>
Result<P> read_fen(const std::string& fen, int size) {
    if constexpr (IsSized<P>)
        return sized::parse_fen(fen, size);
    else
        return parse_fen(fen);
}

}  // namespace

template <class P>
Console<P>::Console(const ConsoleOptions& options, const Tablebase& tb, Context& ctx,
                    std::ostream& out)
    : o_(options), tb_(tb), ctx_(ctx), out_(out), rng_(options.seed) {
    if (o_.defender == "tablebase") return;
    try {
        defender_ = std::make_unique<DefenderChoice>(
            defender_choice(ctx_.graph(), load_defender(o_.database, o_.defender.substr(7))));
    } catch (const std::runtime_error& e) {
        throw DefenderRefused(e.what());
    }
}

template <class P>
Console<P>::~Console() = default;

template <class P>
bool Console<P>::human_to_move() const {
    return (history_.back().side_to_move == Color::White) == o_.human_white;
}

template <class P>
std::string Console<P>::game_over() const {
    const P p = history_.back();
    if (!p.has_rook()) return "draw: the rook is lost (K vs K)";
    if (is_checkmate(p)) return p.side_to_move == Color::Black ? "white mates" : "black mates";
    if (is_stalemate(p)) return "draw: stalemate";
    if (p.halfmove_clock >= FiftyMovePlies) return "draw: the fifty-move rule";
    int repeats = 0;
    for (const P& q : history_)
        repeats += q.side_to_move == p.side_to_move && q.white_king == p.white_king &&
                   q.white_rook == p.white_rook && q.black_king == p.black_king;
    if (repeats >= 3) return "draw: threefold repetition";
    return "";
}

// The board, the last rank at the top, rank numbers right-aligned (" 9" under "10").
template <class P>
void Console<P>::draw_board(const P& p) {
    const int n = board_size(p);
    const int width = n >= 10 ? 2 : 1;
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
    for (int r = n - 1; r >= 0; --r) {
        out_ << fmt::format("{:>{}} ", r + 1, width);
        for (int f = 0; f < n; ++f) {
            const auto s = square_on(p, f, r);
            const char c = s == p.white_king   ? 'K'
                           : s == p.white_rook ? 'R'
                           : s == p.black_king ? 'k'
                                               : '.';
            out_ << " " << glyph(c);
        }
        out_ << "\n";
    }
    out_ << std::string(std::size_t(width) + 1, ' ');
    for (int f = 0; f < n; ++f) out_ << " " << char('a' + f);
    out_ << "\n";
}

template <class P>
void Console<P>::show() {
    const P p = history_.back();
    draw_board(p);
    const std::string over = game_over();
    if (!over.empty()) {
        out_ << "game over: " << over << "\n";
        return;
    }
    const Probe probe = tb_.probe(p);
    out_ << (p.side_to_move == Color::White ? "white" : "black") << " to move; " << describe(probe)
         << "\n";
}

template <class P>
void Console<P>::new_game(const std::string& arg) {
    P start;
    if (arg.empty() || arg == "random") {
        start = random_start<P>(rng_, o_.size);
    } else {
        const auto parsed = read_fen<P>(arg, o_.size);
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

template <class P>
void Console<P>::play(Move m) {
    moves_.push_back(m);
    history_.push_back(make_move(history_.back(), m));
}

template <class P>
typename Console<P>::Move Console<P>::engine_move(const P& p) {
    if (p.side_to_move == Color::Black && defender_) {  // the learned defender's choice
        const auto options = defender_moves(ctx_.graph(), *defender_, p);
        return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng_)];
    }
    if (p.side_to_move == Color::Black) {
        const auto best = tb_.best_moves(p);  // perfect defence
        return best[std::uniform_int_distribution<std::size_t>(0, best.size() - 1)(rng_)];
    }
    typename BoardTypes<P>::Distribution dist;
    try {
        (*make_strategy(o_.strategy, ctx_))(p, dist);
    } catch (const std::exception& e) {
        out_ << e.what() << "; playing the manual strategy\n";
        o_.strategy = "manual";
        dist.clear();
        (*make_strategy("manual", ctx_))(p, dist);
    }
    return dist.sample(rng_);
}

template <class P>
void Console<P>::engine_moves() {
    while (game_over().empty() && !human_to_move()) {
        const P p = history_.back();
        const Move m = engine_move(p);
        out_ << "rookie plays " << to_san(p, m) << "\n";
        play(m);
        show();
    }
}

template <class P>
void Console<P>::print_pgn() {
    BasicPgnGame<P, Move> g;
    g.event = "rookie play";
    g.white = o_.human_white ? "human" : "rookie " + o_.strategy;
    g.black = !o_.human_white ? "human"
              : defender_     ? "rookie learned defender " + o_.defender.substr(7)
                              : "rookie tablebase defence";
    const std::string over = game_over();
    g.result = over == "white mates" ? "1-0" : over.rfind("draw", 0) == 0 ? "1/2-1/2" : "*";
    g.start = start_;
    g.moves = moves_;
    out_ << to_pgn(g);
}

// The move formats, with a legal move of the position on the board as the example (so the
// squares exist on every n), and the commands.
template <class P>
void Console<P>::print_help() {
    const P& p = history_.back();
    const auto moves = legal_moves(p);
    if (moves.empty())
        out_ << "moves in SAN or UCI";
    else
        out_ << "moves in SAN (" << to_san(p, moves[0]) << ") or UCI (" << to_uci(moves[0]) << ")";
    out_ << "; commands: new [FEN|random], undo, hint, explain, fen, pgn, help, quit\n";
}

template <class P>
bool Console<P>::command(const std::string& raw) {
    const std::string line = trim(raw);
    if (line.empty()) return true;
    const std::string word = line.substr(0, line.find(' '));
    const std::string arg = line.size() > word.size() ? trim(line.substr(word.size())) : "";
    if (word == "quit" || word == "exit") return false;
    if (word == "help")
        print_help();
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

template <class P>
void Console<P>::undo() {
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

template <class P>
void Console<P>::hint() {
    const P p = history_.back();
    if (!game_over().empty()) {
        out_ << "the game is over\n";
        return;
    }
    std::string hint;
    for (Move m : tb_.best_moves(p)) hint += (hint.empty() ? "" : " ") + to_san(p, m);
    out_ << (p.side_to_move == Color::White ? "DTM-optimal: " : "longest resistance: ") << hint
         << "\n";
}

template <class P>
void Console<P>::explain() {
    const P p = history_.back();
    if (p.side_to_move != Color::White || !game_over().empty()) {
        out_ << "explain needs white to move\n";
        return;
    }
    const auto a = krk::analyse(p);
    const krk::RState s = krk::rstate(p, a);
    const auto& manual = krk::raction_table()[std::size_t(krk::manual_choice(p, a, s))];
    out_ << "r-state: " << krk::describe_rstate(s) << "\n";
    out_ << "the hand-made strategy plays " << manual.name << ":";
    for (Move m : manual.moves_of(p, a)) out_ << " " << to_san(p, m);
    out_ << "\n";
}

template <class P>
void Console<P>::human_move(const std::string& line) {
    const P p = history_.back();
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

template <class P>
void Console<P>::judge(const P& p, Move move, int dtm_before) {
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

template <class P>
void Console<P>::run(std::istream& in) {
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

template class Console<Position>;
template class Console<sized::Position>;

}  // namespace rookie
