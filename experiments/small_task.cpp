// The grid world and the taxi as tasks (experiments/task.hpp): learning over the relational
// view (rQ-learning) or the flat one (Q-learning, the baseline), the greedy policy's
// evaluation, and example episodes for the paper's path figures.

#include "experiments/small_task.hpp"

#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "learner/chain.hpp"
#include "learner/flat.hpp"
#include "rl/fingerprint.hpp"

namespace rookie {

namespace {

// Up to this many primitive states, the greedy policy is evaluated exactly as a Markov chain
// over every start (a 44 x 45 grid is about the limit, half a gigabyte); beyond, from played
// episodes. Up to CheapStates, an exact evaluation takes milliseconds and is made at every
// learning-curve point; beyond, at checkpoints only, one at a time across parallel runs.
constexpr long ExactStateLimit = 4'000'000;
constexpr long CheapStates = 300'000;
constexpr long SampledEpisodes = 10'000;
std::mutex large_evaluation;

std::array<int, 2> cell_of(const grid::State& s) {
    return {s.agent.y, s.agent.x};
}
std::array<int, 2> cell_of(const taxi::State& s) {
    return {s.taxi.row, s.taxi.col};
}

void describe_goal(const grid::GridWorld&, const grid::State& s, Path& p) {
    p.goal = {s.goal.y, s.goal.x};
}
void describe_goal(const taxi::TaxiWorld& w, const taxi::State& s, Path& p) {
    const auto d = w.layout().ranks[std::size_t(s.destination)];
    p.goal = {d.row, d.col};
    if (s.passenger != w.in_taxi()) {
        const auto at = w.layout().ranks[std::size_t(s.passenger)];
        p.passenger = std::array<int, 2>{at.row, at.col};
    }
}

std::string_view action_name(const grid::GridWorld&, int a) {
    return grid::primitive_name(a);
}
std::string_view action_name(const taxi::TaxiWorld&, int a) {
    return taxi::primitive_name(a);
}

template <class World, bool Flat>
class SmallTask final : public Task {
  public:
    using State = typename World::State;
    SmallTask(World world, const Environment& environment, std::string rspace, std::string hash)
        : Task(environment),
          world_(std::move(world)),
          rspace_(std::move(rspace)),
          hash_(std::move(hash)),
          optimal_(optimal()) {}

    std::string rspace() const override { return rspace_; }
    std::string rspace_hash() const override { return hash_; }
    bool cheap_assessment() const override { return world_.state_count() <= CheapStates; }

    learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set, learn::Rng& rng,
                             long first, long last, const learn::TrainHooks& hooks,
                             std::optional<learn::RModel>* model) const override {
        learn::LearnerSettings s = set;
        s.max_steps = world_.max_steps();
        World w = world_;
        if constexpr (Flat) {
            learn::FlatView<World> view(w);
            return learn::train(view, q, s, rng, first, last, hooks, model);
        } else {
            return learn::train(w, q, s, rng, first, last, hooks, model);
        }
    }

    // The primitive actions the greedy policy chooses among in s.
    std::vector<int> moves(const learn::QTable& q, const State& s) const {
        if constexpr (Flat) {
            return {q.greedy_known(world_.state_id(s), world_.primitive_applicable(s))};
        } else {
            const learn::ActionMask mask = world_.applicable(s);
            if (!mask) return {};
            return world_.instantiations(s, q.greedy_known(world_.rstate(s), mask));
        }
    }

    double optimal() const {
        if constexpr (std::is_same_v<World, grid::GridWorld>) {
            return world_.optimal_mean_steps();
        } else {
            const auto steps = learn::shortest_steps(world_, world_.primitive_count());
            double sum = 0;
            const auto starts = world_.starts();
            for (int s : starts) sum += steps[std::size_t(s)];
            return sum / double(starts.size());
        }
    }

    Assessment assess(const learn::QTable& q) const override {
        if (world_.state_count() <= CheapStates) return exact(q);
        const std::lock_guard lock(large_evaluation);
        return world_.state_count() <= ExactStateLimit ? exact(q) : sampled(q);
    }

    Assessment exact(const learn::QTable& q) const {
        const auto starts = world_.starts();
        const auto r = learn::evaluate_chain(
            world_, [&](const State& s) { return moves(q, s); }, starts, world_.max_steps());
        return {.mean = r.mean_steps,
                .success = r.success_rate,
                .optimal = optimal_,
                .worst = r.worst_steps,
                .method = "exact",
                .starts = long(starts.size())};
    }

    Assessment sampled(const learn::QTable& q) const {
        learn::Rng rng(1);
        double steps = 0, wins = 0, worst = 0;
        for (long e = 0; e < SampledEpisodes; ++e) {
            const Path p = play(q, rng);
            steps += double(p.cells.size() - 1);
            wins += p.success;
            worst = std::max(worst, double(p.cells.size() - 1));
        }
        return {.mean = steps / double(SampledEpisodes),
                .success = wins / double(SampledEpisodes),
                .optimal = optimal_,
                .worst = worst,
                .method = "sampled",
                .starts = SampledEpisodes};
    }

    Path play(const learn::QTable& q, learn::Rng& rng) const {
        Path p;
        State s = world_.start(rng);
        describe_goal(world_, s, p);
        p.cells.push_back(cell_of(s));
        for (int t = 0; t < world_.max_steps(); ++t) {
            const auto acts = moves(q, s);
            if (acts.empty()) break;
            const int a = acts[std::uniform_int_distribution<std::size_t>(0, acts.size() - 1)(rng)];
            const auto st = world_.outcome(s, a);
            p.actions.emplace_back(action_name(world_, a));
            if constexpr (std::is_same_v<World, taxi::TaxiWorld>)
                if (s.passenger != world_.in_taxi() && st.next.passenger == world_.in_taxi())
                    p.pickup_step = t + 1;
            p.cells.push_back(cell_of(st.next));
            if (st.done) {
                p.success = st.success;
                break;
            }
            s = st.next;
        }
        return p;
    }

    std::vector<Path> paths(const learn::QTable& q, int n, learn::Rng& rng) const override {
        std::vector<Path> out;
        for (int i = 0; i < n; ++i) out.push_back(play(q, rng));
        return out;
    }

  private:
    World world_;
    std::string rspace_, hash_;
    double optimal_;
};

}  // namespace

std::string flat_rspace(std::string_view domain, std::string_view environment) {
    return fmt::format("flat: the primitive states and actions of {} {}", domain, environment);
}

std::string flat_rspace_hash(std::string_view domain, std::string_view environment) {
    return learn::fingerprint({flat_rspace(domain, environment)});
}

std::optional<std::string> grid_refusal(const Environment& env) {
    const grid::GridWorld w(env.width, env.height);
    if (!env.flat || w.state_count() <= ExactStateLimit) return std::nullopt;
    return fmt::format(
        "the flat baseline keeps a table over every state: a {} grid has {}; use one of at most "
        "{} states (44 x 45 is the largest square-ish grid)",
        env.label(), w.state_count(), ExactStateLimit);
}

std::unique_ptr<Task> make_grid_task(const Environment& env) {
    const grid::GridWorld w(env.width, env.height);
    if (env.flat) {
        if (auto refused = grid_refusal(env)) throw std::invalid_argument(*refused);
        return std::make_unique<SmallTask<grid::GridWorld, true>>(
            w, env, flat_rspace("grid", env.label()), flat_rspace_hash("grid", env.label()));
    }
    return std::make_unique<SmallTask<grid::GridWorld, false>>(w, env, grid::rspace_names(),
                                                               grid::rspace_hash());
}

std::unique_ptr<Task> make_taxi_task(const Environment& env) {
    const auto layout = taxi::layout_named(env.variant);
    if (!layout)
        throw std::invalid_argument(
            fmt::format("unknown taxi variant '{}' (classic, augmented or modified)", env.variant));
    const taxi::TaxiWorld w(*layout);
    if (env.flat) {
        return std::make_unique<SmallTask<taxi::TaxiWorld, true>>(
            w, env, flat_rspace("taxi", env.label()), flat_rspace_hash("taxi", env.label()));
    }
    return std::make_unique<SmallTask<taxi::TaxiWorld, false>>(w, env, taxi::rspace_names(),
                                                               taxi::rspace_hash());
}

}  // namespace rookie
