// KRK-v0's batches on every board: DomainBatch (domain_batch.hpp) over the 8x8 table domain
// (krk::KrkTableDomain, what makes 8x8 fast) or the n x n one (krk::SizedKrkDomain), each with
// the relational view and the board view, written once over the board.
//
// The views reach a state's position and its legal moves through a "positions" type: read from
// the 8x8 graph (TablePositions) or computed from the n x n position (SizedPositions). Both
// end a game the same way for the observation (docs/python.md): after a step that ends the game
// the state is the white-to-move position white moved from, with the step counted.

#include <fmt/format.h>
#include <array>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>

#include "board/fen.hpp"
#include "board/sized_notation.hpp"
#include "python/batch.hpp"
#include "python/domain_batch.hpp"
#include "python/krk_context.hpp"
#include "relations/relations.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie::python {

KrkContext::KrkContext() : tb(build_tablebase()), graph(tb), tables(graph, tb) {}

const KrkContext& krk_context() {
    static const KrkContext context;
    return context;
}

const sized::SizedTablebase& sized_tablebase(int size) {
    static std::mutex mutex;
    static std::array<std::unique_ptr<const sized::SizedTablebase>, sized::MaxSize + 1> tables;
    const std::lock_guard lock(mutex);
    auto& slot = tables.at(std::size_t(size));
    if (!slot)
        slot = std::make_unique<const sized::SizedTablebase>(sized::build_sized_tablebase(size));
    return *slot;
}

// A start given as a FEN (krk_context.hpp), for KRK-v0's batches and the two-agent game.
sized::Position parse_start(const std::string& fen, int size) {
    const auto p = sized::parse_fen(fen);
    if (!p) throw std::invalid_argument(fmt::format("fen '{}': {}", fen, p.error()));
    if (board_size(*p) != size)
        throw std::invalid_argument(
            fmt::format("fen '{}': the board is {}x{}; this environment plays on {}x{} (size={})",
                        fen, board_size(*p), board_size(*p), size, size, size));
    if (p->side_to_move != Color::White)
        throw std::invalid_argument(
            fmt::format("fen '{}': a start has white to move (the learner plays white)", fen));
    if (!p->has_rook())
        throw std::invalid_argument(fmt::format("fen '{}': a start has the white rook", fen));
    if (!sized::has_legal_move(*p))
        throw std::invalid_argument(fmt::format("fen '{}': white has no legal move", fen));
    return *p;
}

namespace {

// ---- Positions: a state's position, its legal moves, and playing one ----------------------

// 8x8: the graph's stored positions and moves, the table domain's step.
struct TablePositions {
    using D = krk::KrkTableDomain;
    using State = D::State;
    const PositionGraph* graph;

    const Position& position(const State& s) const { return graph->white_position(s.w); }
    std::span<const Move> moves(const State& s) const { return graph->white_moves(s.w); }
    learn::Step<State> play(const D& d, const State& s, int k, learn::Rng& rng) const {
        return d.play_move(s, k, rng);
    }
    State start(const Position& p) const { return {graph->id(p), 0}; }
};

// n x n: the position itself, its moves generated, and the step of a chosen move by the rules
// of domains/krk/domain.hpp: mate +1, stalemate or the rook taken -1 (terminated), no mate by
// white's 50th move -1 (truncated), and the defender's reply drawn uniformly from its legal
// moves (random) or from the tablebase's longest resistance (optimal).
struct SizedPositions {
    using D = krk::SizedKrkDomain;
    using State = D::State;
    const sized::SizedTablebase* tb;
    Defender defender;

    const sized::Position& position(const State& s) const { return s.position; }
    sized::MoveList moves(const State& s) const { return sized::legal_moves(s.position); }
    State start(const sized::Position& p) const { return {p, 0}; }

    learn::Step<State> play(const D&, const State& s, int k, learn::Rng& rng) const {
        learn::Step<State> out;
        out.next = {s.position, s.moves + 1};
        const sized::Position after = make_move(s.position, moves(s)[std::size_t(k)]);
        const sized::MoveList replies = sized::legal_moves(after);
        if (replies.empty()) {
            out.done = true;
            out.success = sized::in_check(after);
            out.reward = out.success ? krk::MateReward : krk::DrawReward;
            return out;
        }
        const sized::MoveList chosen =
            defender == Defender::Random ? replies : tb->best_moves(after);
        const auto pick = std::uniform_int_distribution<std::size_t>(0, chosen.size() - 1)(rng);
        const sized::Position next = make_move(after, chosen[pick]);
        if (!next.has_rook()) {
            out.done = true;
            out.reward = krk::DrawReward;
            return out;
        }
        out.next.position = next;
        if (s.moves + 1 >= FiftyMoveLimit) {
            out.done = out.truncated = true;
            out.reward = krk::DrawReward;
        }
        return out;
    }
};

// After a step that ends the game (terminated), the position white moved from.
template <class State>
learn::Step<State> settled(const State& s, learn::Step<State> st) {
    if (st.done && !st.truncated) {
        const int moves = st.next.moves;
        st.next = s;
        st.next.moves = moves;
    }
    return st;
}

// ---- Views ----------------------------------------------------------------------------------

// The relation bits and the 27 r-actions, the domain's own step.
template <class D>
struct KrkRelationalView : RelationalView<D> {
    learn::Step<typename D::State> play(D& d, const typename D::State& s, int a,
                                        learn::Rng& rng) const {
        return settled(s, d.step(s, a, rng));
    }
};

// The piece planes and the 2 n^2 encoded moves (krk_context.hpp).
template <class Positions>
struct BoardView {
    using D = typename Positions::D;
    using State = typename Positions::State;
    Positions at;

    void observe(const D&, const State& s, std::uint8_t* out, std::int64_t*) const {
        write_planes(at.position(s), out);
    }
    void offered(const D&, const State& s, std::uint8_t* out, int actions) const {
        std::memset(out, 0, std::size_t(actions));
        const auto& p = at.position(s);
        for (const auto m : at.moves(s)) out[encode_move(p, m)] = 1;
    }
    learn::Step<State> play(D& d, const State& s, int a, learn::Rng& rng) const {
        const auto& p = at.position(s);
        const auto moves = at.moves(s);
        for (std::size_t k = 0; k < moves.size(); ++k)
            if (encode_move(p, moves[k]) == a) return settled(s, at.play(d, s, int(k), rng));
        throw std::logic_error("a masked move was played");  // step() checks the mask first
    }
    std::uint64_t key(const D& d, const State& s) const { return d.rstate(s); }
};

// ---- The batches ----------------------------------------------------------------------------

// Both views of one domain; `positions` reaches its positions, `to_state` makes a start.
template <class D, class Positions, class ToState>
std::unique_ptr<Batch> krk_batch(int n, const KrkOptions& o, D domain, Positions positions,
                                 ToState to_state) {
    using State = typename D::State;
    auto render = [positions](const State& s) { return to_fen(positions.position(s)); };
    auto start = [positions, to_state, size = o.size](const std::string& fen) {
        return positions.start(to_state(parse_start(fen, size)));
    };
    if (o.board)
        return std::make_unique<DomainBatch<D, BoardView<Positions>>>(
            n, board_actions(o.size), ObsKind::Planes,
            std::vector<long>{BoardPlanes, o.size, o.size}, 0, FiftyMoveLimit, krk::DrawReward,
            nullptr, domain, BoardView<Positions>{positions}, render, start);
    return std::make_unique<DomainBatch<D, KrkRelationalView<D>>>(
        n, krk::RActionCount, ObsKind::Bits, std::vector<long>{krk::RelationCount}, 0,
        FiftyMoveLimit, krk::DrawReward, nullptr, domain,
        KrkRelationalView<D>{{krk::RelationCount}}, render, start);
}

}  // namespace

std::unique_ptr<Batch> make_krk(int n, KrkOptions o) {
    if (o.size < sized::MinSize || o.size > sized::MaxSize)
        throw std::invalid_argument(
            fmt::format("size={}: expected {} to {}", o.size, sized::MinSize, sized::MaxSize));
    const Defender defender = o.optimal_defender ? Defender::Optimal : Defender::Random;
    if (o.size == 8 && o.tables) {
        const KrkContext& c = krk_context();
        return krk_batch(n, o, krk::KrkTableDomain(defender, c.tables), TablePositions{&c.graph},
                         [](const sized::Position& p) { return sized::to_8x8(p); });
    }
    const sized::SizedTablebase& tb = sized_tablebase(o.size);
    return krk_batch(n, o, krk::SizedKrkDomain(defender, tb), SizedPositions{&tb, defender},
                     [](const sized::Position& p) { return p; });
}

}  // namespace rookie::python
