#include "app/uci_engine.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "app/strategies.hpp"
#include "app/tablebase_source.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "domains/krk/learned.hpp"
#include "ractions/ractions.hpp"
#include "store/database.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

std::vector<std::string_view> words(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        const std::size_t start = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i > start) out.push_back(s.substr(start, i - start));
    }
    return out;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string join(const std::vector<std::string_view>& w, std::size_t from, std::size_t to) {
    std::string out;
    for (std::size_t i = from; i < to && i < w.size(); ++i)
        out += (out.empty() ? "" : " ") + std::string(w[i]);
    return out;
}

constexpr std::string_view StartPos = "rnbqkbnr/pppppppp/8/8/8/8/PPPPPPPP/RNBQKBNR w KQkq - 0 1";

}  // namespace

UciEngine::UciEngine(Writer write) : write_(std::move(write)) {}

UciEngine::~UciEngine() {
    quit();
}

void UciEngine::send(const std::string& line) {
    std::lock_guard lock(out_mutex_);
    write_(line);
}

void UciEngine::quit() {
    finish_search();
}

void UciEngine::finish_search() {
    {
        std::lock_guard lock(search_mutex_);
        release_ = true;
    }
    released_.notify_all();
    if (worker_.joinable()) worker_.join();
}

const Tablebase& UciEngine::tablebase() {
    if (!tablebase_) {
        const std::filesystem::path path = database_.empty() ? store::database_path(std::nullopt)
                                                             : std::filesystem::path(database_);
        try {
            tablebase_ = std::make_unique<Tablebase>(load_tablebase(path, true));
        } catch (const store::StoreError& e) {
            send(fmt::format("info string {}; using a tablebase built in memory", e.what()));
            tablebase_ = std::make_unique<Tablebase>(load_tablebase("", true));
        }
    }
    return *tablebase_;
}

bool UciEngine::handle(std::string_view raw) {
    std::string_view line = raw;
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
    const auto w = words(line);
    if (w.empty()) return true;
    const std::string cmd = std::string(w[0]);
    const std::string_view rest =
        w.size() > 1 ? line.substr(std::size_t(w[1].data() - line.data())) : "";
    if (cmd == "uci") {
        send("id name rookie 0.1.0");
        send("id author the rookie developers");
        send(
            "option name Strategy type combo default tablebase var tablebase var manual var "
            "learned var random");
        send("option name Policy type string default <empty>");
        send("option name Database type string default <empty>");
        send("option name Hash type spin default 16 min 1 max 1024");
        send("option name Threads type spin default 1 min 1 max 64");
        send("option name Move Overhead type spin default 10 min 0 max 5000");
        send("uciok");
    } else if (cmd == "isready") {
        send("readyok");
    } else if (cmd == "debug") {
        debug_ = w.size() > 1 && w[1] == "on";
    } else if (cmd == "setoption") {
        finish_search();
        set_option(rest);
    } else if (cmd == "ucinewgame") {
        finish_search();
        rng_.seed(20261212);
        context_.reset();  // a policy retrained since is loaded afresh
    } else if (cmd == "position") {
        finish_search();
        set_position(rest);
    } else if (cmd == "go") {
        finish_search();
        go(rest);
    } else if (cmd == "stop" || cmd == "ponderhit") {
        // Releases a held bestmove; a stray stop (nothing held) is ignored.
        {
            std::lock_guard lock(search_mutex_);
            release_ = true;
        }
        released_.notify_all();
    } else if (cmd == "quit") {
        quit();
        return false;
    } else {
        send(fmt::format("info string unknown command '{}'", cmd));
    }
    return true;
}

void UciEngine::set_option(std::string_view args) {
    // setoption name <id, may contain spaces> [value <x, may contain spaces>]
    const auto w = words(args);
    std::size_t name_at = 0, value_at = w.size();
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (lower(w[i]) == "name" && name_at == 0) name_at = i + 1;
        if (lower(w[i]) == "value") {
            value_at = i;
            break;
        }
    }
    if (w.empty() || lower(w[0]) != "name") {
        send("info string setoption needs 'name <id> [value <x>]'");
        return;
    }
    const std::string name = lower(join(w, name_at, value_at));
    std::string value = join(w, value_at + 1, w.size());
    if (value == "<empty>") value.clear();
    if (name == "strategy") {
        const std::string v = lower(value);
        if (v == "tablebase" || v == "manual" || v == "learned" || v == "random")
            strategy_ = v;
        else
            send(fmt::format(
                "info string Strategy must be tablebase, manual, learned or random, not '{}'",
                value));
    } else if (name == "policy") {
        policy_ = value;
    } else if (name == "database") {
        database_ = value;
        tablebase_.reset();
        context_.reset();
    } else if (name == "hash" || name == "threads" || name == "move overhead") {
        // Accepted for GUIs; a tablebase probe needs neither memory, threads nor time.
    } else {
        send(fmt::format("info string unknown option '{}'", join(w, name_at, value_at)));
    }
}

void UciEngine::set_position(std::string_view args) {
    position_.reset();
    const auto w = words(args);
    if (w.empty()) {
        position_error_ = "position needs 'startpos' or 'fen <FEN>'";
        send("info string " + position_error_);
        return;
    }
    std::size_t moves_at = w.size();
    for (std::size_t i = 0; i < w.size(); ++i)
        if (w[i] == "moves") {
            moves_at = i;
            break;
        }
    std::string fen;
    if (w[0] == "startpos")
        fen = std::string(StartPos);
    else if (w[0] == "fen")
        fen = join(w, 1, moves_at);
    else {
        position_error_ = fmt::format("position needs 'startpos' or 'fen', not '{}'", w[0]);
        send("info string " + position_error_);
        return;
    }
    auto parsed = parse_fen_oriented(fen);
    if (!parsed) {
        position_error_ = w[0] == "startpos" ? "the start position is not a KRK position"
                                             : "cannot play this position: " + parsed.error();
        send("info string " + position_error_);
        return;
    }
    OrientedPosition o = *parsed;
    for (std::size_t i = moves_at + 1; i < w.size(); ++i) {
        // Moves arrive in the original colours; the engine plays the oriented position.
        const std::string_view text = w[i];
        const auto from = text.size() == 4 ? parse_square(text.substr(0, 2)) : std::nullopt;
        const auto to = text.size() == 4 ? parse_square(text.substr(2, 2)) : std::nullopt;
        if (!from || !to) {
            position_error_ = fmt::format("move '{}' in the move list is not UCI notation", text);
            send("info string " + position_error_);
            return;
        }
        const auto move = parse_uci_move(o.position, to_uci(o.from_original(Move(*from, *to))));
        if (!move) {
            position_error_ = fmt::format("illegal move '{}' in the move list", text);
            send("info string " + position_error_);
            return;
        }
        o.position = make_move(o.position, *move);
    }
    position_ = o;
}

void UciEngine::go(std::string_view args) {
    const auto w = words(args);
    bool hold = false;
    static const std::vector<std::string> with_value = {
        "wtime", "btime", "winc", "binc", "movestogo", "depth", "nodes", "mate", "movetime"};
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (w[i] == "infinite" || w[i] == "ponder") {
            hold = true;
        } else if (std::find(with_value.begin(), with_value.end(), std::string(w[i])) !=
                   with_value.end()) {
            if (i + 1 >= w.size() ||
                w[i + 1].find_first_not_of("-0123456789") != std::string_view::npos)
                send(fmt::format("info string go {} needs a number", w[i]));
            else
                ++i;
        } else if (w[i] == "searchmoves") {
            break;  // a KRK position has its answer; restricting the root is not supported
        } else {
            send(fmt::format("info string go: unknown parameter '{}'", w[i]));
        }
    }
    {
        std::lock_guard lock(search_mutex_);
        holding_ = hold;
        release_ = false;
    }
    worker_ = std::thread([this, hold] { think(hold); });
}

void UciEngine::think(bool hold) {
    std::string best = "0000";
    try {
        best = choose_move();
    } catch (const std::exception& e) {  // never silence: say why and answer 0000
        send(fmt::format("info string cannot play: {}", e.what()));
        best = "0000";
    }
    if (hold) {
        std::unique_lock lock(search_mutex_);
        released_.wait(lock, [this] { return release_; });
    }
    send("bestmove " + best);
}

std::string UciEngine::choose_move() {
    std::string best = "0000";
    if (!position_) {
        send("info string " + position_error_);
    } else {
        const OrientedPosition& o = *position_;
        const Position& p = o.position;
        const MoveList legal = legal_moves(p);
        if (legal.empty()) {
            send(in_check(p) ? "info depth 0 score mate 0" : "info depth 0 score cp 0");
        } else if (!p.has_rook()) {
            best = to_uci(o.to_original(legal[0]));
            send(fmt::format("info depth 1 score cp 0 pv {}", best));
        } else {
            const Tablebase& tb = tablebase();
            Move move = legal[0];
            if (p.side_to_move == Color::Black) {
                // The defender: the longest resistance (the first of the best replies).
                move = tb.best_moves(p)[0];
            } else if (strategy_ == "tablebase") {
                move = tb.best_moves(p)[0];
            } else {
                const std::string key = strategy_ + "\n" + policy_ + "\n" + database_;
                if (!context_ || context_key_ != key) {
                    context_ = std::make_unique<StrategyContext>(tb);
                    context_->set_policy_source(database_.empty()
                                                    ? store::database_path(std::nullopt)
                                                    : std::filesystem::path(database_),
                                                policy_);
                    context_key_ = key;
                }
                std::string note;
                std::optional<MovePolicy> policy;
                try {
                    policy = make_strategy(strategy_, *context_);
                } catch (const std::exception& e) {
                    note = fmt::format("info string {}; playing the manual strategy", e.what());
                    policy = make_strategy("manual", *context_);
                }
                if (!note.empty()) send(note);
                MoveDistribution dist;
                (*policy)(p, dist);
                move = dist.sample(rng_);
                if (strategy_ != "random") {
                    const krk::Analysis a = krk::analyse(p);
                    const krk::RState s = krk::rstate(p, a);
                    const int choice = strategy_ == "learned" && note.empty()
                                           ? krk::learned_choice(context_->learned(), p, a, s)
                                           : krk::manual_choice(p, a, s);
                    send(fmt::format("info string rstate {} raction {}", krk::describe_rstate(s),
                                     krk::raction_table()[std::size_t(choice)].name));
                }
            }
            // The principal variation: this move, then best play by both sides.
            std::string pv = to_uci(o.to_original(move));
            Position q = make_move(p, move);
            for (int plies = 0; plies < 64 && q.has_rook(); ++plies) {
                const MoveList next = tb.best_moves(q);
                if (next.empty()) break;
                pv += " " + to_uci(o.to_original(next[0]));
                q = make_move(q, next[0]);
            }
            // The score of the move played (a strategy may play worse than the best move).
            const Position after = make_move(p, move);
            const Probe next =
                after.has_rook() ? tb.probe(after) : Probe{Outcome::Draw, std::nullopt};
            std::string score;
            if (next.outcome == Outcome::Draw)
                score = "cp 0";
            else if (p.side_to_move == Color::White)
                score = fmt::format("mate {}", *next.dtm + 1);
            else
                score = fmt::format("mate -{}", *next.dtm);
            send(fmt::format("info depth 1 score {} pv {}", score, pv));
            best = to_uci(o.to_original(move));
        }
    }
    return best;
}

}  // namespace rookie
