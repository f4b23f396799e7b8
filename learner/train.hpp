#pragma once
// The training loop: episodes of learning with hooks for progress, learning-curve points and
// checkpoints, stoppable between episodes.

#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

#include "learner/model_learning.hpp"
#include "learner/rq_learning.hpp"

namespace rookie::learn {

/// Primitive steps per episode over a block of episodes (the paper's figure 9 plots these).
struct CurvePoint {
    long episode = 0;  // the last episode of the block
    double mean_steps = 0;
    double sd_steps = 0;
    int min_steps = 0;
    int max_steps = 0;
    double success_rate = 0;
    // The greedy policy at this point, evaluated by the domain (exactly where it can), when
    // the hooks ask for it: mean steps and success probability.
    std::optional<double> greedy_mean, greedy_success;
};

struct TrainHooks {
    long curve_every = 500;
    std::function<void(const CurvePoint&)> on_curve;
    // Fills a curve point's greedy_* fields at the first curve point at or after every
    // multiple of assess_every (0: never).
    long assess_every = 0;
    std::function<void(CurvePoint&)> assess;
    long checkpoint_every = 0;  // 0: none
    std::function<void(long episodes_done)> on_checkpoint;
    std::function<void(long episodes_done, const EpisodeResult&)> on_episode;
    std::function<bool()> should_stop;  // checked between episodes
};

struct TrainResult {
    long episodes_done = 0;  // the episode count reached (including earlier ones when resumed)
    bool stopped = false;    // should_stop() ended it early
    std::vector<CurvePoint> curve;
};

namespace detail {

// The loop every method shares: `episode()` learns from one game; `publish()` brings q up to
// date before anything reads it (the model-based learner keeps its values elsewhere).
template <class Episode, class Publish>
TrainResult train_loop(long first, long last, const TrainHooks& hooks, Episode episode,
                       Publish publish) {
    TrainResult out;
    out.episodes_done = first;
    std::vector<EpisodeResult> block;
    long next_assess =
        hooks.assess_every > 0 ? (first / hooks.assess_every + 1) * hooks.assess_every : 0;
    for (long e = first; e < last; ++e) {
        if (hooks.should_stop && hooks.should_stop()) {
            out.stopped = true;
            break;
        }
        const EpisodeResult r = episode();
        out.episodes_done = e + 1;
        block.push_back(r);
        if (hooks.on_episode) hooks.on_episode(out.episodes_done, r);
        if (hooks.curve_every > 0 && out.episodes_done % hooks.curve_every == 0) {
            CurvePoint c;
            c.episode = out.episodes_done;
            double sum = 0, sq = 0, wins = 0;
            c.min_steps = block.front().steps;
            c.max_steps = block.front().steps;
            for (const auto& b : block) {
                sum += b.steps;
                sq += double(b.steps) * b.steps;
                wins += b.success;
                c.min_steps = std::min(c.min_steps, b.steps);
                c.max_steps = std::max(c.max_steps, b.steps);
            }
            const double n = double(block.size());
            c.mean_steps = sum / n;
            c.sd_steps = std::sqrt(std::max(0.0, sq / n - c.mean_steps * c.mean_steps));
            c.success_rate = wins / n;
            // The first curve point at or after each multiple of assess_every.
            if (hooks.assess && hooks.assess_every > 0 && out.episodes_done >= next_assess) {
                publish();
                hooks.assess(c);
                next_assess = (out.episodes_done / hooks.assess_every + 1) * hooks.assess_every;
            }
            out.curve.push_back(c);
            if (hooks.on_curve) hooks.on_curve(c);
            block.clear();
        }
        if (hooks.checkpoint_every > 0 && out.episodes_done % hooks.checkpoint_every == 0 &&
            hooks.on_checkpoint) {
            publish();
            hooks.on_checkpoint(out.episodes_done);
        }
    }
    publish();
    return out;
}

}  // namespace detail

/// Learns from episode `first` (0, or where a resumed run left off) up to `last`, by
/// set.method. The model-based learner learns into `*model` when given one: an empty one gets
/// a new model, a full one (the model a resumed run stored) is continued. Without it the
/// learner keeps a model of its own, which starts empty, so that a run resumed without its
/// model would not continue the same run. Throws std::invalid_argument for a model of another
/// number of r-actions than the domain's.
template <Domain D>
TrainResult train(D& domain, QTable& q, const LearnerSettings& set, Rng& rng, long first, long last,
                  const TrainHooks& hooks = {}, std::optional<RModel>* model = nullptr) {
    if (set.method == Method::Model) {
        std::optional<RModel> own;
        if (!model) model = &own;
        if (!*model) model->emplace(domain.action_count(), q.order());
        if ((*model)->actions() != domain.action_count())
            throw std::invalid_argument("the stored model has another number of r-actions");
        RModel& m = **model;
        return detail::train_loop(
            first, last, hooks, [&] { return model_episode(domain, m, set, rng); },
            [&] { m.publish(q, set.gamma); });
    }
    return detail::train_loop(
        first, last, hooks, [&] { return learn_episode(domain, q, set, rng); }, [] {});
}

}  // namespace rookie::learn
