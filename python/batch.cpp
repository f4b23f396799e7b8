// The batched environments' base and the grid's and the taxi's batches (KRK's are in
// krk_batch.cpp): DomainBatch (domain_batch.hpp) over each domain and its views.

#include "python/batch.hpp"

#include <fmt/format.h>

#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "learner/flat.hpp"
#include "python/domain_batch.hpp"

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
