// The two-agent KRK game (krk_game.hpp): the board's move generator and KRK-v0's views,
// masks, r-action moves and starts, with each side's move played on its own turn.

#include "python/krk_game.hpp"

#include <fmt/format.h>
#include <bit>
#include <cstring>
#include <random>
#include <stdexcept>

#include "board/random_position.hpp"
#include "board/rules.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/defender.hpp"
#include "domains/krk/domain.hpp"
#include "python/krk_context.hpp"
#include "ractions/ractions.hpp"
#include "relations/advice.hpp"
#include "relations/pool.hpp"
#include "relations/relations.hpp"

namespace rookie::python {

namespace {

// The moves of r-action `action` in white-to-move p, as bits over legal_moves(p): the order
// KRK-v0's domain draws them in (domains/krk/domain.cpp).
std::uint64_t raction_moves(const sized::Position& p, const krk::SizedAnalysis& a, int action) {
    const auto own = krk::raction_table()[std::size_t(action)].moves_of(p, a);
    const auto legal = sized::legal_moves(p);
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < legal.size(); ++k)
        if (own.contains(legal[k])) bits |= std::uint64_t{1} << k;
    return bits;
}

// The r-actions offered in white-to-move p: applicable in its r-state and with a move.
learn::ActionMask offered_ractions(const sized::Position& p) {
    const krk::SizedAnalysis a = krk::analyse(p);
    const krk::RState st = krk::rstate(p, a);
    learn::ActionMask mask = 0;
    const auto& table = krk::raction_table();
    for (int k = 0; k < krk::RActionCount; ++k)
        if (krk::applicable(table[std::size_t(k)], st) && raction_moves(p, a, k) != 0)
            mask |= learn::ActionMask{1} << k;
    return mask;
}

// The k-th set bit of a mask, k uniform: KRK-v0's draw of an r-action's move.
int pick_bit(std::uint64_t mask, learn::Rng& rng) {
    int k = std::uniform_int_distribution<int>(0, std::popcount(mask) - 1)(rng);
    for (;; mask &= mask - 1)
        if (k-- == 0) return std::countr_zero(mask);
}

// Black's action of a king move: the index of its step in KingSteps.
int step_of(sized::Move m) {
    const int df = sized::file_of(m.to()) - sized::file_of(m.from());
    const int dr = sized::rank_of(m.to()) - sized::rank_of(m.from());
    for (int a = 0; a < BlackActions; ++a)
        if (KingSteps[std::size_t(a)][0] == df && KingSteps[std::size_t(a)][1] == dr) return a;
    throw std::logic_error("a black move that is not a king step");
}

// Black's relations in p (domains/krk/defender.hpp), bit i = black_relations()[i].
std::uint64_t black_bits(const sized::Position& p) {
    std::uint64_t bits = 0;
    const auto& relations = krk::black_relations();
    for (int i = 0; i < krk::BlackRelationCount; ++i)
        if (krk::holds(relations[std::size_t(i)], p)) bits |= std::uint64_t{1} << i;
    return bits;
}

void write_bits(std::uint64_t bits, int count, std::uint8_t* out) {
    for (int i = 0; i < count; ++i) out[i] = std::uint8_t(bits >> i & 1);
}

// A start drawn as KRK-v0 draws it: on 8x8 the 8x8 board's draw (its table domain's start),
// elsewhere the n x n board's.
sized::Position draw_start(int size, learn::Rng& rng) {
    if (size == 8) return sized::from_8x8(random_position(rng, Color::White));
    return sized::random_position(rng, size, Color::White);
}

}  // namespace

const char* to_string(Ending e) {
    switch (e) {
        case Ending::None:
            return "";
        case Ending::Mate:
            return "mate";
        case Ending::Stalemate:
            return "stalemate";
        case Ending::RookTaken:
            return "rook taken";
        case Ending::FiftyMoves:
            return "fifty-move rule";
    }
    return "";
}

KrkGame::KrkGame(int size, bool board) : size_(size), board_(board) {
    if (size < sized::MinSize || size > sized::MaxSize)
        throw std::invalid_argument(
            fmt::format("size={}: expected {} to {}", size, sized::MinSize, sized::MaxSize));
    std::random_device entropy;  // until seed()
    rng_.seed((std::uint64_t{entropy()} << 32) ^ std::uint64_t{entropy()});
    reset();
}

int KrkGame::action_count(int agent) const {
    if (agent == BlackAgent) return BlackActions;
    return board_ ? board_actions(size_) : krk::RActionCount;
}

std::vector<long> KrkGame::obs_shape(int agent) const {
    if (board_) return {BoardPlanes, size_, size_};
    return {agent == WhiteAgent ? krk::RelationCount : krk::BlackRelationCount};
}

long KrkGame::obs_size(int agent) const {
    long n = 1;
    for (const long d : obs_shape(agent)) n *= d;
    return n;
}

void KrkGame::reset() {
    begin(draw_start(size_, rng_));
}

void KrkGame::reset_to(const std::string& fen) {
    begin(parse_start(fen, size_));
}

void KrkGame::begin(const sized::Position& start) {
    pos_ = white_seen_ = black_seen_ = start;
    moves_ = 0;
    ending_ = Ending::None;
}

const sized::Position& KrkGame::seen(int agent) const {
    return agent == WhiteAgent ? white_seen_ : black_seen_;
}

void KrkGame::observe(int agent, std::uint8_t* out) const {
    const sized::Position& p = seen(agent);
    if (board_)
        write_planes(p, out);
    else if (agent == WhiteAgent)
        write_bits(krk::rstate(p), krk::RelationCount, out);
    else
        write_bits(black_bits(p), krk::BlackRelationCount, out);
}

std::uint64_t KrkGame::key(int agent) const {
    return agent == WhiteAgent ? std::uint64_t(krk::rstate(white_seen_)) : black_bits(black_seen_);
}

void KrkGame::mask(int agent, std::uint8_t* out) const {
    const int count = action_count(agent);
    std::memset(out, 0, std::size_t(count));
    if (ending_ != Ending::None || agent != to_move()) return;
    if (agent == BlackAgent) {
        for (const auto m : sized::legal_moves(pos_)) out[step_of(m)] = 1;
    } else if (board_) {
        for (const auto m : sized::legal_moves(pos_)) out[encode_move(pos_, m)] = 1;
    } else {
        const learn::ActionMask offered = offered_ractions(pos_);
        for (int a = 0; a < count; ++a) out[a] = std::uint8_t(offered >> a & 1);
    }
}

double KrkGame::step(int action) {
    if (ending_ != Ending::None)
        throw std::invalid_argument(
            fmt::format("the game is over ({}); call reset() first", to_string(ending_)));
    const int agent = to_move();
    std::vector<std::uint8_t> offered(std::size_t(action_count(agent)));
    mask(agent, offered.data());
    if (action < 0 || action >= action_count(agent) || !offered[std::size_t(action)])
        throw std::invalid_argument(fmt::format("action {} is not offered to {} here", action,
                                                agent == WhiteAgent ? "white" : "black"));
    return agent == WhiteAgent ? step_white(action) : step_black(action);
}

// White's move: the encoded move, or one of the r-action's moves drawn as KRK-v0 draws it;
// the game ends if black then has no move.
double KrkGame::step_white(int action) {
    const auto legal = sized::legal_moves(pos_);
    std::size_t k = 0;
    if (board_) {
        while (encode_move(pos_, legal[k]) != action) ++k;
    } else {
        k = std::size_t(pick_bit(raction_moves(pos_, krk::analyse(pos_), action), rng_));
    }
    pos_ = black_seen_ = make_move(pos_, legal[k]);
    ++moves_;
    if (sized::has_legal_move(pos_)) return 0;
    ending_ = sized::in_check(pos_) ? Ending::Mate : Ending::Stalemate;
    return ending_ == Ending::Mate ? krk::MateReward : krk::DrawReward;
}

// Black's king step; the game ends with the rook taken, or by the fifty-move rule after its
// reply to white's FiftyMoveLimit-th move.
double KrkGame::step_black(int action) {
    for (const auto m : sized::legal_moves(pos_)) {
        if (step_of(m) != action) continue;
        pos_ = make_move(pos_, m);
        break;
    }
    if (!pos_.has_rook()) {
        ending_ = Ending::RookTaken;
        return krk::DrawReward;
    }
    white_seen_ = pos_;
    if (moves_ < FiftyMoveLimit) return 0;
    ending_ = Ending::FiftyMoves;
    return krk::DrawReward;
}

std::string KrkGame::render() const {
    return sized::to_fen(pos_);
}

}  // namespace rookie::python
