#include "experiments/krk_task.hpp"

#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/strategies.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

// KRK on either board: the domain learns from `Source` (the 8x8 tables, the n x n tablebase),
// and the greedy policy, made by `Play` from a Q-table, is evaluated exactly on `Graph`.
template <class Domain, class Source, class Graph, class Play>
class KrkTask final : public Task {
  public:
    KrkTask(const Environment& environment, const Source& source, const Graph& graph, Play play)
        : Task(environment), source_(source), graph_(graph), play_(std::move(play)) {}

    std::string rspace() const override { return krk::rspace_names(); }
    std::string rspace_hash() const override { return krk::rspace_hash(); }
    // An exact evaluation over all starts takes about a second: at checkpoints only.
    bool cheap_assessment() const override { return false; }

    learn::TrainResult train(learn::QTable& q, const learn::LearnerSettings& set, learn::Rng& rng,
                             long first, long last, const learn::TrainHooks& hooks,
                             std::optional<learn::RModel>* model) const override {
        Domain domain(environment().defender, source_);
        return learn::train(domain, q, set, rng, first, last, hooks, model);
    }

    Assessment assess(const learn::QTable& q) const override {
        const ExactEvaluation e = evaluate_exact(graph_, play_(q), Defender::Random);
        return {.mean = e.mean_white_moves,
                .success = 1 - e.draw_probability_mean,
                .optimal = std::nullopt,
                .worst = e.max_white_moves,
                .method = "exact",
                .starts = long(e.starts)};
    }

    std::vector<Path> paths(const learn::QTable&, int, learn::Rng&) const override { return {}; }

  private:
    const Source& source_;
    const Graph& graph_;
    Play play_;
};

template <class Domain, class Source, class Graph, class Play>
std::unique_ptr<Task> make(const Environment& environment, const Source& source, const Graph& graph,
                           Play play) {
    return std::make_unique<KrkTask<Domain, Source, Graph, Play>>(environment, source, graph,
                                                                  std::move(play));
}

}  // namespace

std::unique_ptr<Task> make_sized_krk_task(const Environment& environment,
                                          const sized::SizedTablebase& tb,
                                          const sized::SizedGraph& graph) {
    return make<krk::SizedKrkDomain>(environment, tb, graph, [](const learn::QTable& q) {
        return krk::sized_learned_policy(q);
    });
}

std::unique_ptr<Task> make_krk_task(const Environment& environment, StrategyContext& krk) {
    const krk::KrkTables& tables = krk.tables();
    return make<krk::KrkTableDomain>(
        environment, tables, krk.graph(),
        [&tables](const learn::QTable& q) { return krk::learned_policy(q, tables); });
}

}  // namespace rookie
