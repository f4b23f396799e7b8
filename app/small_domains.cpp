#include "app/small_domains.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "learner/chain.hpp"
#include "learner/fingerprint.hpp"
#include "learner/flat.hpp"

namespace rookie {

namespace {

// Larger state spaces are evaluated from played episodes (a 44 x 45 grid is about the limit).
constexpr long ExactStateLimit = 4'000'000;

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
class Impl final : public SmallDomain {
  public:
    using State = typename World::State;
    Impl(World world, std::string domain, std::string environment, std::string rspace,
         std::string hash)
        : world_(std::move(world)),
          domain_(std::move(domain)),
          environment_(std::move(environment)),
          rspace_(std::move(rspace)),
          hash_(std::move(hash)) {}

    std::string domain() const override { return domain_; }
    std::string environment() const override { return environment_; }
    bool flat() const override { return Flat; }
    std::string rspace() const override { return rspace_; }
    std::string rspace_hash() const override { return hash_; }
    int max_steps() const override { return world_.max_steps(); }
    long state_count() const override { return world_.state_count(); }

    learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set, learn::Rng& rng,
                             long first, long last, const learn::TrainHooks& hooks) const override {
        learn::LearnerSettings s = set;
        s.max_steps = world_.max_steps();
        World w = world_;
        if constexpr (Flat) {
            learn::FlatView<World> view(w);
            return learn::train(view, q, s, rng, first, last, hooks);
        } else {
            return learn::train(w, q, s, rng, first, last, hooks);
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

    SmallEvaluation evaluate(const learn::QTable& q, std::uint64_t seed,
                             long episodes) const override {
        SmallEvaluation out;
        out.optimal_steps = optimal();
        if (world_.state_count() <= ExactStateLimit) {
            const auto starts = world_.starts();
            const auto r = learn::evaluate_chain(
                world_, [&](const State& s) { return moves(q, s); }, starts, world_.max_steps());
            out.method = "exact";
            out.mean_steps = r.mean_steps;
            out.success_rate = r.success_rate;
            out.worst_steps = r.worst_steps;
            out.starts = long(starts.size());
            return out;
        }
        learn::Rng rng(seed);
        double steps = 0, wins = 0;
        for (long e = 0; e < episodes; ++e) {
            const Path p = play(q, rng);
            steps += double(p.cells.size() - 1);
            wins += p.success;
            out.worst_steps = std::max(out.worst_steps, double(p.cells.size() - 1));
        }
        out.method = "sampled";
        out.mean_steps = steps / double(episodes);
        out.success_rate = wins / double(episodes);
        out.starts = episodes;
        return out;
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
    std::string domain_, environment_, rspace_, hash_;
};

}  // namespace

std::string flat_rspace(const std::string& domain, const std::string& environment) {
    return fmt::format("flat: the primitive states and actions of {} {}", domain, environment);
}

std::unique_ptr<SmallDomain> SmallDomain::make(const std::string& domain,
                                               const std::string& environment, bool flat) {
    const std::string flat_text = flat_rspace(domain, environment);
    const std::string flat_hash = learn::fingerprint({flat_text});
    if (domain == "grid") {
        std::string error;
        const auto size = grid::parse_size(environment, error);
        if (!size) throw std::invalid_argument(error);
        grid::GridWorld w(size->first, size->second);
        const std::string env = fmt::format("{}x{}", size->first, size->second);
        if (flat && w.state_count() > ExactStateLimit)
            throw std::invalid_argument(fmt::format(
                "the flat baseline keeps a table over every state: a {} grid has {}; use one of "
                "at most {} states (44 x 45 is the largest square-ish grid)",
                env, w.state_count(), ExactStateLimit));
        if (flat)
            return std::make_unique<Impl<grid::GridWorld, true>>(w, domain, env, flat_text,
                                                                 flat_hash);
        return std::make_unique<Impl<grid::GridWorld, false>>(w, domain, env, grid::rspace_names(),
                                                              grid::rspace_hash());
    }
    if (domain == "taxi") {
        auto layout = taxi::layout_named(environment);
        if (!layout)
            throw std::invalid_argument(fmt::format(
                "unknown taxi variant '{}' (classic, augmented or modified)", environment));
        taxi::TaxiWorld w(*layout);
        if (flat)
            return std::make_unique<Impl<taxi::TaxiWorld, true>>(w, domain, environment, flat_text,
                                                                 flat_hash);
        return std::make_unique<Impl<taxi::TaxiWorld, false>>(
            w, domain, environment, taxi::rspace_names(), taxi::rspace_hash());
    }
    throw std::invalid_argument(fmt::format("unknown domain '{}' (krk, grid or taxi)", domain));
}

}  // namespace rookie
