#include "play/uci_engine.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/self_play.hpp"
#include "experiments/strategies.hpp"
#include "experiments/tablebase_source.hpp"
#include "play/version.hpp"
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

// The strategies the Strategy option offers (experiments/strategies.hpp makes each), the
// default first.
constexpr std::array<std::string_view, 5> UciStrategies = {"tablebase", "manual", "learned",
                                                           "scratch", "random"};

// The principal variation: `move`, then best play by both sides, in the original colours.
std::string principal_variation(const Tablebase& tb, const OrientedPosition& o, Move move) {
    std::string pv = to_uci(o.to_original(move));
    Position q = make_move(o.position, move);
    for (int plies = 0; plies < 64 && q.has_rook(); ++plies) {
        const MoveList next = tb.best_moves(q);
        if (next.empty()) break;
        pv += " " + to_uci(o.to_original(next[0]));
        q = make_move(q, next[0]);
    }
    return pv;
}

// The UCI score of `move` from p (a strategy may play worse than the best move).
std::string score_of(const Tablebase& tb, const Position& p, Move move) {
    const Position after = make_move(p, move);
    const Probe next = after.has_rook() ? tb.probe(after) : Probe{Outcome::Draw, std::nullopt};
    if (next.outcome == Outcome::Draw) return "cp 0";
    if (p.side_to_move == Color::White) return fmt::format("mate {}", *next.dtm + 1);
    return fmt::format("mate -{}", *next.dtm);
}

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
        identify();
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
        if (context_) context_->forget_policy();  // a policy retrained since is read afresh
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

void UciEngine::identify() {
    send("id name rookie " + std::string(version()));
    send("id author the rookie developers");
    std::string strategies =
        fmt::format("option name Strategy type combo default {}", UciStrategies[0]);
    for (std::string_view s : UciStrategies) strategies += fmt::format(" var {}", s);
    send(strategies);
    send("option name Policy type string default <empty>");
    std::string shields = "option name Shield type combo default progress";
    for (const std::string& m : shield_names()) shields += " var " + m;
    send(shields);
    send("option name Database type string default <empty>");
    send("option name Defender type string default tablebase");
    send("option name Hash type spin default 16 min 1 max 1024");
    send("option name Threads type spin default 1 min 1 max 64");
    send("option name Move Overhead type spin default 10 min 0 max 5000");
    send("uciok");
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
        if (std::find(UciStrategies.begin(), UciStrategies.end(), v) != UciStrategies.end())
            strategy_ = v;
        else
            send(
                fmt::format("info string Strategy must be tablebase, manual, learned, scratch or "
                            "random, not '{}'",
                            value));
    } else if (name == "policy") {
        policy_ = value;
    } else if (name == "shield") {
        const std::string v = lower(value);
        if (parse_shield(v))
            shield_ = v;
        else
            send(fmt::format("info string Shield must be progress, budget or none, not '{}'",
                             value));
    } else if (name == "defender") {
        defender_ = value.empty() ? "tablebase" : value;
        defender_choice_.reset();
    } else if (name == "database") {
        database_ = value;
        tablebase_.reset();
        context_.reset();
        defender_choice_.reset();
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
    if (!position_) {
        send("info string " + position_error_);
        return "0000";
    }
    const OrientedPosition& o = *position_;
    const Position& p = o.position;
    const MoveList legal = legal_moves(p);
    if (legal.empty()) {
        send(in_check(p) ? "info depth 0 score mate 0" : "info depth 0 score cp 0");
        return "0000";
    }
    if (!p.has_rook()) {
        const std::string best = to_uci(o.to_original(legal[0]));
        send(fmt::format("info depth 1 score cp 0 pv {}", best));
        return best;
    }
    const Tablebase& tb = tablebase();
    // The defender plays the longest resistance (the first of the best replies), or the
    // Defender option's learned defender.
    const Move move = p.side_to_move == Color::Black  ? defender_move(tb, p)
                      : strategy_ == UciStrategies[0] ? tb.best_moves(p)[0]
                                                      : strategy_move(tb, p);
    send(fmt::format("info depth 1 score {} pv {}", score_of(tb, p, move),
                     principal_variation(tb, o, move)));
    return to_uci(o.to_original(move));
}

Move UciEngine::defender_move(const Tablebase& tb, const Position& p) {
    if (defender_ == "tablebase") return tb.best_moves(p)[0];
    if (!defender_choice_) try {
            if (!defender_.starts_with("policy:") || defender_.size() == 7)
                throw std::runtime_error(
                    fmt::format("Defender must be tablebase or policy:NAME, not '{}'", defender_));
            const auto db = database_.empty() ? store::database_path(std::nullopt)
                                              : std::filesystem::path(database_);
            defender_choice_ = std::make_unique<DefenderChoice>(defender_choice(
                strategy_context(tb).graph(), load_defender(db, defender_.substr(7))));
        } catch (const std::exception& e) {
            send(fmt::format("info string {}; playing the tablebase defence", e.what()));
            defender_ = "tablebase";
            return tb.best_moves(p)[0];
        }
    const auto options = defender_moves(strategy_context(tb).graph(), *defender_choice_, p);
    send(fmt::format("info string defender {}: {} of {} moves", defender_.substr(7), options.size(),
                     legal_moves(p).size()));
    return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng_)];
}

StrategyContext& UciEngine::strategy_context(const Tablebase& tb) {
    const std::string key = strategy_ + "\n" + policy_ + "\n" + shield_ + "\n" + database_;
    if (!context_ || context_key_ != key) {
        // The graph, tables and proof depend on the tablebase alone, and a new tablebase (the
        // Database option) drops the context with it: another strategy, policy or shield keeps
        // them.
        if (!context_) context_ = std::make_unique<StrategyContext>(tb);
        context_->forget_policy();
        context_->set_policy_source(database_.empty() ? store::database_path(std::nullopt)
                                                      : std::filesystem::path(database_),
                                    policy_);
        context_->set_shield(*parse_shield(shield_));
        context_key_ = key;
    }
    return *context_;
}

Move UciEngine::strategy_move(const Tablebase& tb, const Position& p) {
    StrategyContext& context = strategy_context(tb);
    bool fallback = false;
    std::optional<MovePolicy> policy;
    try {
        policy = make_strategy(strategy_, context);
    } catch (const std::exception& e) {
        send(fmt::format("info string {}; playing the manual strategy", e.what()));
        policy = make_strategy("manual", context);
        fallback = true;
    }
    MoveDistribution dist;
    (*policy)(p, dist);
    const Move move = dist.sample(rng_);
    if (strategy_ == "scratch" && !fallback) {
        // The learned view of the choice: the leaf its move leads to, and that leaf's value.
        const krk::ScratchPolicy& learned = context.scratch().policy;
        const std::uint32_t b = context.graph().id(make_move(p, move));
        const krk::PoolTree::Key leaf = learned.tree.leaf(context.black_pool()[b]);
        const auto value = learned.value.find(leaf);
        send(context.graph().black_mated(b)
                 ? std::string("info string leaf mate")
                 : fmt::format("info string leaf {} value {:.3f}", learned.tree.describe(leaf),
                               value == learned.value.end() ? 0.0 : value->second));
    } else if (strategy_ != "random") {
        // The relational view of the choice: the r-state and the r-action it played.
        const krk::Analysis a = krk::analyse(p);
        const krk::RState s = krk::rstate(p, a);
        const bool learned = strategy_ == "learned" && !fallback;
        const bool guarded = learned && shielded(strategy_, context);
        const int choice = guarded   ? context.learned_game().last().action
                           : learned ? krk::learned_choice(context.learned(), p, a, s)
                                     : krk::manual_choice(p, a, s);
        std::string shield;
        if (guarded)
            shield = fmt::format(
                " shield {} bound {}{}{}", shield_,
                context.certificate().bound(context.graph().id(p)),
                shield_ == "budget" ? fmt::format(" budget {}", context.learned_game().budget())
                                    : std::string(),
                context.learned_game().last().overridden ? " (learned choice set aside)" : "");
        send(fmt::format("info string rstate {} raction {}{}", krk::describe_rstate(s),
                         krk::raction_table()[std::size_t(choice)].name, shield));
    }
    return move;
}

}  // namespace rookie
