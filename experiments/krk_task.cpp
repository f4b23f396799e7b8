#include "experiments/krk_task.hpp"

#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/strategies.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

// KRK on either board: the table domain learns from the board's tables (shared, or owned),
// and the greedy policy, read from the same tables, is evaluated exactly on their graph.
template <class P>
class KrkTask final : public Task {
  public:
    using Tables = krk::BasicKrkTables<P>;
    KrkTask(const Environment& environment, const Tables& tables)
        : Task(environment), tables_(tables) {}
    KrkTask(const Environment& environment, std::unique_ptr<const Tables> owned)
        : Task(environment), owned_(std::move(owned)), tables_(*owned_) {}

    std::string rspace() const override { return krk::rspace_names(); }
    std::string rspace_hash() const override { return krk::rspace_hash(); }
    // An exact evaluation over all starts takes about a second: at checkpoints only.
    bool cheap_assessment() const override { return false; }

    learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set, learn::Rng& rng,
                             long first, long last, const learn::TrainHooks& hooks,
                             std::optional<learn::RModel>* model) const override {
        krk::BasicKrkTableDomain<P> domain(environment().defender, tables_);
        return learn::train(domain, q, set, rng, first, last, hooks, model);
    }

    Assessment assess(const learn::QTable& q) const override {
        const ExactEvaluation e =
            evaluate_exact(tables_.graph(), krk::learned_policy(q, tables_), Defender::Random);
        return {.mean = e.mean_white_moves,
                .success = 1 - e.draw_probability_mean,
                .optimal = std::nullopt,
                .worst = e.max_white_moves,
                .method = "exact",
                .starts = long(e.starts)};
    }

    std::vector<Path> paths(const learn::QTable&, int, learn::Rng&) const override { return {}; }

  private:
    std::unique_ptr<const Tables> owned_;
    const Tables& tables_;
};

}  // namespace

std::unique_ptr<Task> make_sized_krk_task(const Environment& environment,
                                          const sized::SizedTablebase& tb,
                                          const sized::SizedGraph& graph) {
    return std::make_unique<KrkTask<sized::Position>>(
        environment, std::make_unique<const krk::SizedKrkTables>(graph, tb));
}

std::unique_ptr<Task> make_krk_task(const Environment& environment, StrategyContext& krk) {
    return std::make_unique<KrkTask<Position>>(environment, krk.tables());
}

}  // namespace rookie
