// The batched environments' base and the grid's and the taxi's batches (KRK's are in
// krk_batch.cpp): DomainBatch (domain_batch.hpp) over each domain and its views.

#include "python/batch.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <climits>

#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "learner/flat.hpp"
#include "python/domain_batch.hpp"

namespace rookie::python {

Batch::Batch(int n, int actions, ObsKind kind, std::vector<long> shape, long count, int max_steps,
             double illegal_reward)
    : n_(n),
      actions_(actions),
      kind_(kind),
      shape_(std::move(shape)),
      count_(count),
      max_steps_(max_steps),
      illegal_reward_(illegal_reward) {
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
    illegal.assign(std::size_t(n), 0);
    ended.assign(std::size_t(n), 0);
    steps.assign(std::size_t(n), 0);
}

namespace {

// The penalty of an action outside the mask (batch.hpp's IllegalAction): the grid's step cost,
// and Taxi-v3's -10 for a pickup or dropoff that cannot be done.
constexpr double GridIllegalReward = -1.0;
constexpr double TaxiIllegalReward = -10.0;

// A start given as a state id (decimal, 0 <= id < count) that `usable` accepts.
template <class World, class Usable>
auto state_start(std::shared_ptr<World> world, std::int64_t count, Usable usable, const char* why) {
    return [world, count, usable, why](const std::string& text) {
        std::int64_t id = -1;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, id);
        if (ec != std::errc{} || ptr != end || id < 0 || id >= count)
            throw std::invalid_argument(
                fmt::format("state={}: expected a state id from 0 to {}", text, count - 1));
        const auto s = world->state_at(int(id));
        if (!usable(*world, s)) throw std::invalid_argument(fmt::format("state={}: {}", id, why));
        return s;
    };
}

}  // namespace

std::unique_ptr<Batch> make_grid(int n, int width, int height, bool relational) {
    std::string error;
    if (!grid::parse_size(fmt::format("{}x{}", width, height), error))
        throw std::invalid_argument(fmt::format("size=({}, {}): {}", width, height, error));
    auto world = std::make_shared<grid::GridWorld>(width, height);
    auto render = [w = world.get()](const grid::State& s) {
        return fmt::format("agent ({}, {}) goal ({}, {}) on {}x{}", s.agent.x, s.agent.y, s.goal.x,
                           s.goal.y, w->width(), w->height());
    };
    // Ids past an int are not enumerable (grid.hpp's state_at): a start id must fit one.
    const std::int64_t count = std::min<std::int64_t>(world->state_count(), INT32_MAX);
    auto start = state_start(
        world, count,
        [](const grid::GridWorld& w, const grid::State& s) { return !w.in_goal_position(s); },
        "the agent is on the goal (a start has them apart)");
    if (relational)
        return std::make_unique<DomainBatch<grid::GridWorld, RelationalView<grid::GridWorld>>>(
            n, grid::RActionCount, ObsKind::Bits, std::vector<long>{grid::RelationCount}, 0,
            world->max_steps(), GridIllegalReward, world, *world,
            RelationalView<grid::GridWorld>{grid::RelationCount}, render, start);
    using Flat = learn::FlatView<grid::GridWorld>;
    return std::make_unique<DomainBatch<Flat, DiscreteView<Flat>>>(
        n, grid::PrimitiveCount, ObsKind::Discrete, std::vector<long>{}, world->state_count(),
        world->max_steps(), GridIllegalReward, world, Flat(*world), DiscreteView<Flat>{{0}}, render,
        start);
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
    auto start = state_start(
        world, world->state_count(),
        [](const taxi::TaxiWorld&, const taxi::State& s) { return s.passenger != s.destination; },
        "the passenger is already at the destination");
    if (relational)
        return std::make_unique<DomainBatch<taxi::TaxiWorld, RelationalView<taxi::TaxiWorld>>>(
            n, taxi::RActionCount, ObsKind::Bits, std::vector<long>{taxi::RelationCount}, 0,
            taxi::TaxiWorld::max_steps(), TaxiIllegalReward, world, *world,
            RelationalView<taxi::TaxiWorld>{taxi::RelationCount}, render, start);
    using Flat = learn::FlatView<taxi::TaxiWorld>;
    return std::make_unique<DomainBatch<Flat, DiscreteView<Flat>>>(
        n, taxi::PrimitiveCount, ObsKind::Discrete, std::vector<long>{}, world->state_count(),
        taxi::TaxiWorld::max_steps(), TaxiIllegalReward, world, Flat(*world),
        DiscreteView<Flat>{{0}}, render, start);
}

}  // namespace rookie::python
