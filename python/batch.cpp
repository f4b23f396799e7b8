// The batched environments: one template over a domain and a view of it (how its states are
// observed, which actions they offer, how an action is played).

#include "python/batch.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cstring>
#include <functional>
#include <random>

#include "board/fen.hpp"
#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "learner/flat.hpp"
#include "python/krk_context.hpp"
#include "relations/relations.hpp"
#include "tablebase/retrograde.hpp"

namespace rookie::python {

Batch::Batch(int n, int actions, ObsKind kind, std::vector<long> shape, long count, int max_steps)
    : n_(n),
      actions_(actions),
      kind_(kind),
      shape_(std::move(shape)),
      count_(count),
      max_steps_(max_steps) {
    if (n < 1) throw std::invalid_argument(fmt::format("num_envs must be at least 1, not {}", n));
    size_ = 1;
    for (long d : shape_) size_ *= d;
    const std::size_t cells = std::size_t(n) * std::size_t(size_);
    // Both kinds of buffer, so that neither pointer is ever null (a Discrete observation's
    // bytes are unused, as are the ids of the others).
    obs_id.assign(std::size_t(n), 0);
    final_obs_id.assign(std::size_t(n), 0);
    obs.assign(cells, 0);
    final_obs.assign(cells, 0);
    mask.assign(std::size_t(n) * std::size_t(actions), 0);
    reward.assign(std::size_t(n), 0);
    terminated.assign(std::size_t(n), 0);
    truncated.assign(std::size_t(n), 0);
    success.assign(std::size_t(n), 0);
    ended.assign(std::size_t(n), 0);
    steps.assign(std::size_t(n), 0);
}

KrkContext::KrkContext() : tb(build_tablebase()), graph(tb), tables(graph, tb) {}

const KrkContext& krk_context() {
    static const KrkContext context;
    return context;
}

void write_planes(const Position& p, std::uint8_t* out) {
    std::memset(out, 0, BoardPlanes * 64);
    out[index(p.white_king)] = 1;
    if (p.has_rook()) out[64 + index(p.white_rook)] = 1;
    out[128 + index(p.black_king)] = 1;
}

namespace {

// ---- Views: observation, offered actions, step ----------------------------------------------

// The r-state as relation bits; the domain's r-actions.
template <class D>
struct RelationalView {
    int relations;
    void observe(const D& d, const typename D::State& s, std::uint8_t* out, std::int64_t*) const {
        const learn::RStateKey key = d.rstate(s);
        for (int r = 0; r < relations; ++r) out[r] = std::uint8_t(key >> r & 1);
    }
    void offered(const D& d, const typename D::State& s, std::uint8_t* out, int actions) const {
        const learn::ActionMask m = d.applicable(s);
        for (int a = 0; a < actions; ++a) out[a] = std::uint8_t(m >> a & 1);
    }
    learn::Step<typename D::State> play(D& d, const typename D::State& s, int a,
                                        learn::Rng& rng) const {
        return d.step(s, a, rng);
    }
    std::uint64_t key(const D& d, const typename D::State& s) const { return d.rstate(s); }
};

// The primitive state id (learn::FlatView's r-state) and primitive actions.
template <class D>
struct DiscreteView : RelationalView<D> {
    void observe(const D& d, const typename D::State& s, std::uint8_t*, std::int64_t* id) const {
        *id = std::int64_t(d.rstate(s));
    }
};

// KRK's piece planes and the 128 encoded moves.
struct BoardView {
    using D = krk::KrkTableDomain;
    const PositionGraph* graph;
    void observe(const D&, const D::State& s, std::uint8_t* out, std::int64_t*) const {
        write_planes(graph->white_position(s.w), out);
    }
    void offered(const D&, const D::State& s, std::uint8_t* out, int actions) const {
        std::memset(out, 0, std::size_t(actions));
        const Position& p = graph->white_position(s.w);
        for (Move m : graph->white_moves(s.w)) out[encode_move(p, m)] = 1;
    }
    learn::Step<D::State> play(D& d, const D::State& s, int a, learn::Rng& rng) const {
        const Position& p = graph->white_position(s.w);
        const auto moves = graph->white_moves(s.w);
        for (std::size_t k = 0; k < moves.size(); ++k)
            if (encode_move(p, moves[k]) == a) return d.play_move(s, int(k), rng);
        throw std::logic_error("a masked move was played");  // step() checks the mask first
    }
    std::uint64_t key(const D& d, const D::State& s) const { return d.rstate(s); }
};

// ---- The batch ------------------------------------------------------------------------------

template <class D, class View>
class DomainBatch final : public Batch {
  public:
    using State = typename D::State;
    using Render = std::function<std::string(const State&)>;

    DomainBatch(int n, int actions, ObsKind kind, std::vector<long> shape, long count,
                int max_steps, std::shared_ptr<void> owner, D domain, View view, Render render)
        : Batch(n, actions, kind, std::move(shape), count, max_steps),
          owner_(std::move(owner)),
          domain_(std::move(domain)),
          view_(view),
          render_(std::move(render)),
          state_(std::size_t(n)),
          rng_(std::size_t(n)),
          played_(std::size_t(n), 0) {
        std::random_device entropy;  // until reset(seed=...) reseeds a copy
        for (auto& rng : rng_)
            rng.seed((std::uint64_t{entropy()} << 32) ^ std::uint64_t{entropy()});
        for (int i = 0; i < n; ++i) reset(i);
    }

    void seed(int i, std::uint64_t seed) override { rng_[std::size_t(i)].seed(seed); }

    void reset(int i) override {
        const auto k = std::size_t(i);
        state_[k] = domain_.start(rng_[k]);
        steps[k] = played_[k] = 0;
        ended[k] = 0;
        write(i, obs.data(), obs_id.data());
    }

    void step(const std::int64_t* actions, bool autoreset) override {
        for (int i = 0; i < num_envs(); ++i) check(i, actions[i]);
        for (int i = 0; i < num_envs(); ++i) {
            const auto k = std::size_t(i);
            const auto st = view_.play(domain_, state_[k], int(actions[i]), rng_[k]);
            state_[k] = st.next;
            steps[k] = ++played_[k];
            reward[k] = st.reward;
            success[k] = st.success;
            const bool limit = !st.done && max_steps() > 0 && steps[k] >= max_steps();
            truncated[k] = st.truncated || limit;
            terminated[k] = st.done && !st.truncated;
            write(i, obs.data(), obs_id.data());
            if (!st.done && !limit) continue;
            if (autoreset) {
                write(i, final_obs.data(), final_obs_id.data());
                const std::int32_t length = steps[k];
                reset(i);
                steps[k] = length;  // the ended episode's length, reported with this step
                played_[k] = 0;
            } else {
                ended[k] = 1;
            }
        }
    }

    [[nodiscard]] std::string render(int i) const override {
        return render_(state_[std::size_t(i)]);
    }
    [[nodiscard]] std::uint64_t key(int i) const override {
        return view_.key(domain_, state_[std::size_t(i)]);
    }

  private:
    void check(int i, std::int64_t a) const {
        if (ended[std::size_t(i)])
            throw std::invalid_argument(
                fmt::format("environment {}: the episode is over; call reset() first", i));
        if (a < 0 || a >= action_count())
            throw std::invalid_argument(fmt::format(
                "environment {}: action {} is out of range 0..{}", i, a, action_count() - 1));
        if (!mask[std::size_t(i) * std::size_t(action_count()) + std::size_t(a)])
            throw std::invalid_argument(
                fmt::format("environment {}: action {} is not offered here (see "
                            "info['action_mask'])",
                            i, a));
    }

    void write(int i, std::uint8_t* bytes, std::int64_t* ids) {
        const auto k = std::size_t(i);
        view_.observe(domain_, state_[k], bytes + k * std::size_t(obs_size()), ids + k);
        view_.offered(domain_, state_[k], mask.data() + k * std::size_t(action_count()),
                      action_count());
    }

    std::shared_ptr<void> owner_;  // what the domain refers to
    D domain_;
    View view_;
    Render render_;
    std::vector<State> state_;
    std::vector<learn::Rng> rng_;
    std::vector<std::int32_t> played_;  // steps of the running episode
};

}  // namespace

std::unique_ptr<Batch> make_krk(int n, KrkOptions o) {
    const KrkContext& c = krk_context();
    const krk::KrkTableDomain domain(o.optimal_defender ? Defender::Optimal : Defender::Random,
                                     c.tables);
    auto render = [&c](const krk::KrkTableState& s) { return to_fen(c.graph.white_position(s.w)); };
    if (o.board)
        return std::make_unique<DomainBatch<krk::KrkTableDomain, BoardView>>(
            n, BoardActions, ObsKind::Planes, std::vector<long>{BoardPlanes, 8, 8}, 0,
            FiftyMoveLimit, nullptr, domain, BoardView{&c.graph}, render);
    return std::make_unique<DomainBatch<krk::KrkTableDomain, RelationalView<krk::KrkTableDomain>>>(
        n, krk::RActionCount, ObsKind::Bits, std::vector<long>{krk::RelationCount}, 0,
        FiftyMoveLimit, nullptr, domain, RelationalView<krk::KrkTableDomain>{krk::RelationCount},
        render);
}

std::unique_ptr<Batch> make_grid(int n, int width, int height, bool relational) {
    std::string error;
    if (!grid::parse_size(fmt::format("{}x{}", width, height), error))
        throw std::invalid_argument(fmt::format("size=({}, {}): {}", width, height, error));
    auto world = std::make_shared<grid::GridWorld>(width, height);
    auto render = [w = world.get()](const grid::State& s) {
        return fmt::format("agent ({}, {}) goal ({}, {}) on {}x{}", s.agent.x, s.agent.y, s.goal.x,
                           s.goal.y, w->width(), w->height());
    };
    if (relational)
        return std::make_unique<DomainBatch<grid::GridWorld, RelationalView<grid::GridWorld>>>(
            n, grid::RActionCount, ObsKind::Bits, std::vector<long>{grid::RelationCount}, 0,
            world->max_steps(), world, *world, RelationalView<grid::GridWorld>{grid::RelationCount},
            render);
    using Flat = learn::FlatView<grid::GridWorld>;
    const long count = world->state_count();
    return std::make_unique<DomainBatch<Flat, DiscreteView<Flat>>>(
        n, grid::PrimitiveCount, ObsKind::Discrete, std::vector<long>{}, count, world->max_steps(),
        world, Flat(*world), DiscreteView<Flat>{{0}}, render);
}

std::unique_ptr<Batch> make_taxi(int n, const std::string& variant, bool relational) {
    auto layout = taxi::layout_named(variant);
    if (!layout)
        throw std::invalid_argument(
            fmt::format("unknown taxi variant '{}' (classic, augmented or modified)", variant));
    auto world = std::make_shared<taxi::TaxiWorld>(*layout);
    auto render = [w = world.get()](const taxi::State& s) {
        std::string where =
            s.passenger == w->in_taxi()
                ? std::string("in the taxi")
                : fmt::format("at {}", w->layout().rank_letters[std::size_t(s.passenger)]);
        return fmt::format("{}passenger {}, destination {}\n", w->layout().picture(s.taxi), where,
                           w->layout().rank_letters[std::size_t(s.destination)]);
    };
    if (relational)
        return std::make_unique<DomainBatch<taxi::TaxiWorld, RelationalView<taxi::TaxiWorld>>>(
            n, taxi::RActionCount, ObsKind::Bits, std::vector<long>{taxi::RelationCount}, 0,
            taxi::TaxiWorld::max_steps(), world, *world,
            RelationalView<taxi::TaxiWorld>{taxi::RelationCount}, render);
    using Flat = learn::FlatView<taxi::TaxiWorld>;
    return std::make_unique<DomainBatch<Flat, DiscreteView<Flat>>>(
        n, taxi::PrimitiveCount, ObsKind::Discrete, std::vector<long>{}, world->state_count(),
        taxi::TaxiWorld::max_steps(), world, Flat(*world), DiscreteView<Flat>{{0}}, render);
}

}  // namespace rookie::python
