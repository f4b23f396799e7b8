#pragma once
// The one Batch implementation (batch.hpp): a template over a domain (rl/domain.hpp) and a view
// of it, which says how a state is observed, which actions it offers and how an action is
// played. batch.cpp instantiates it for the grid and the taxi, krk_batch.cpp for KRK on every
// board.
//
//   View::observe(d, s, bytes, id)    the observation: bytes (Bits, Planes) or an id (Discrete)
//   View::offered(d, s, mask, count)  one byte per action, 1 where the action is offered
//   View::play(d, s, a, rng)          the step of action a (the batch checked the mask)
//   View::key(d, s)                   the r-state key (info["rstate"])

#include <fmt/format.h>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "python/batch.hpp"
#include "rl/domain.hpp"

namespace rookie::python {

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

template <class D, class View>
class DomainBatch final : public Batch {
  public:
    using State = typename D::State;
    using Render = std::function<std::string(const State&)>;
    /// A start given as text (KRK: a FEN); throws std::invalid_argument naming what is wrong.
    using ParseStart = std::function<State(const std::string&)>;

    DomainBatch(int n, int actions, ObsKind kind, std::vector<long> shape, long count,
                int max_steps, std::shared_ptr<void> owner, D domain, View view, Render render,
                ParseStart parse_start = nullptr)
        : Batch(n, actions, kind, std::move(shape), count, max_steps),
          owner_(std::move(owner)),
          domain_(std::move(domain)),
          view_(view),
          render_(std::move(render)),
          parse_start_(std::move(parse_start)),
          state_(std::size_t(n)),
          rng_(std::size_t(n)),
          played_(std::size_t(n), 0) {
        std::random_device entropy;  // until reset(seed=...) reseeds a copy
        for (auto& rng : rng_)
            rng.seed((std::uint64_t{entropy()} << 32) ^ std::uint64_t{entropy()});
        for (int i = 0; i < n; ++i) reset(i);
    }

    void seed(int i, std::uint64_t seed) override { rng_[std::size_t(i)].seed(seed); }

    void reset(int i) override { begin(i, domain_.start(rng_[std::size_t(i)])); }

    void reset_to(int i, const std::string& start) override {
        if (!parse_start_) throw std::invalid_argument("this environment takes no start position");
        begin(i, parse_start_(start));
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
    void begin(int i, const State& s) {
        const auto k = std::size_t(i);
        state_[k] = s;
        steps[k] = played_[k] = 0;
        ended[k] = 0;
        write(i, obs.data(), obs_id.data());
    }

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
    ParseStart parse_start_;
    std::vector<State> state_;
    std::vector<learn::Rng> rng_;
    std::vector<std::int32_t> played_;  // steps of the running episode
};

}  // namespace rookie::python
