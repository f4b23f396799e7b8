#include "experiments/krk_task.hpp"

#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/strategies.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

class KrkTask final : public Task {
  public:
    KrkTask(const Environment& environment, StrategyContext& krk)
        : Task(environment), graph_(krk.graph()), tables_(krk.tables()) {}

    std::string rspace() const override { return krk::rspace_names(); }
    std::string rspace_hash() const override { return krk::rspace_hash(); }
    // An exact evaluation over all starts takes about a second: at checkpoints only.
    bool cheap_assessment() const override { return false; }

    learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set, learn::Rng& rng,
                             long first, long last, const learn::TrainHooks& hooks,
                             std::optional<learn::RModel>* model) const override {
        krk::KrkTableDomain domain(environment().defender, tables_);
        return learn::train(domain, q, set, rng, first, last, hooks, model);
    }

    Assessment assess(const learn::QTable& q) const override {
        const ExactEvaluation e =
            evaluate_exact(graph_, krk::learned_policy(q, tables_), Defender::Random);
        return {.mean = e.mean_white_moves,
                .success = 1 - e.draw_probability_mean,
                .optimal = std::nullopt,
                .worst = e.max_white_moves,
                .method = "exact",
                .starts = long(e.starts)};
    }

    std::vector<Path> paths(const learn::QTable&, int, learn::Rng&) const override { return {}; }

  private:
    const PositionGraph& graph_;
    const krk::KrkTables& tables_;
};

class SizedKrkTask final : public Task {
  public:
    SizedKrkTask(const Environment& environment, const sized::SizedTablebase& tb,
                 const sized::SizedGraph& graph)
        : Task(environment), tb_(tb), graph_(graph) {}

    std::string rspace() const override { return krk::rspace_names(); }
    std::string rspace_hash() const override { return krk::rspace_hash(); }
    bool cheap_assessment() const override { return false; }

    learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set, learn::Rng& rng,
                             long first, long last, const learn::TrainHooks& hooks,
                             std::optional<learn::RModel>* model) const override {
        krk::SizedKrkDomain domain(environment().defender, tb_);
        return learn::train(domain, q, set, rng, first, last, hooks, model);
    }

    Assessment assess(const learn::QTable& q) const override {
        const ExactEvaluation e =
            evaluate_exact(graph_, krk::sized_learned_policy(q), Defender::Random);
        return {.mean = e.mean_white_moves,
                .success = 1 - e.draw_probability_mean,
                .optimal = std::nullopt,
                .worst = e.max_white_moves,
                .method = "exact",
                .starts = long(e.starts)};
    }

    std::vector<Path> paths(const learn::QTable&, int, learn::Rng&) const override { return {}; }

  private:
    const sized::SizedTablebase& tb_;
    const sized::SizedGraph& graph_;
};

}  // namespace

std::unique_ptr<Task> make_sized_krk_task(const Environment& environment,
                                          const sized::SizedTablebase& tb,
                                          const sized::SizedGraph& graph) {
    return std::make_unique<SizedKrkTask>(environment, tb, graph);
}

std::unique_ptr<Task> make_krk_task(const Environment& environment, StrategyContext& krk) {
    return std::make_unique<KrkTask>(environment, krk);
}

}  // namespace rookie
