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
#include <sstream>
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
                int max_steps, double illegal_reward, std::shared_ptr<void> owner, D domain,
                View view, Render render, ParseStart parse_start)
        : Batch(n, actions, kind, std::move(shape), count, max_steps, illegal_reward),
          owner_(std::move(owner)),
          domain_(std::move(domain)),
          view_(view),
          render_(std::move(render)),
          parse_start_(std::move(parse_start)),
          state_(std::size_t(n)),
          rng_(std::size_t(n)),
          played_(std::size_t(n), 0),
          start_rng_(std::size_t(n)),
          start_text_(std::size_t(n)),
          events_(std::size_t(n)) {
        std::random_device entropy;  // until reset(seed=...) reseeds a copy
        for (auto& rng : rng_)
            rng.seed((std::uint64_t{entropy()} << 32) ^ std::uint64_t{entropy()});
        for (int i = 0; i < n; ++i) reset(i);
    }

    void seed(int i, std::uint64_t seed) override {
        rng_[std::size_t(i)].seed(seed);
        events_[std::size_t(i)].push_back({'s', seed});
    }

    void reset(int i) override {
        open_log(i, "");
        begin(i, domain_.start(rng_[std::size_t(i)]));
    }

    void reset_to(int i, const std::string& start) override {
        const State s = parse_start_(start);  // first: a bad start changes nothing
        open_log(i, start);
        begin(i, s);
    }

    void step(const std::int64_t* actions, Autoreset autoreset) override {
        for (int i = 0; i < num_envs(); ++i) check(i, actions[i], autoreset);
        for (int i = 0; i < num_envs(); ++i) step_one(i, actions[i], autoreset);
    }

    [[nodiscard]] std::string snapshot(int i) const override {
        const auto k = std::size_t(i);
        std::ostringstream out;
        out << "rng " << start_rng_[k] << '\n';
        out << (start_text_[k].empty() ? std::string("reset") : "start " + start_text_[k]) << '\n';
        for (const auto& [kind, value] : events_[k])
            out << (kind == 's' ? "seed " : "step ") << value << '\n';
        return out.str();
    }

    // The events of a log, in order: "rng STATE" (the generator), "reset" (a start drawn from
    // it), "start TEXT", "seed S", "step A" (an action, played as it was: the batch's options
    // are the same and its log ends where a same-step autoreset would have begun a new one).
    void restore(int i, const std::string& snapshot) override {
        std::istringstream lines(snapshot);
        std::string line;
        try {
            while (std::getline(lines, line)) replay(i, line);
        } catch (const std::logic_error& e) {  // std::invalid_argument, std::out_of_range
            reset(i);
            throw std::invalid_argument(
                fmt::format("environment {}: not a snapshot of this "
                            "environment ({})",
                            i, e.what()));
        }
    }

    [[nodiscard]] std::string render(int i) const override {
        return render_(state_[std::size_t(i)]);
    }
    [[nodiscard]] std::uint64_t key(int i) const override {
        return view_.key(domain_, state_[std::size_t(i)]);
    }

  private:
    void replay(int i, const std::string& line) {
        const auto space = line.find(' ');
        const std::string event = line.substr(0, space);
        const std::string rest = space == std::string::npos ? "" : line.substr(space + 1);
        if (event == "rng") {
            std::istringstream in(rest);
            in >> rng_[std::size_t(i)];
            if (!in) throw std::invalid_argument("a bad generator state");
        } else if (event == "reset") {
            reset(i);
        } else if (event == "start") {
            reset_to(i, rest);
        } else if (event == "seed") {
            seed(i, std::stoull(rest));
        } else if (event == "step") {
            const std::int64_t a = std::stoll(rest);
            check(i, a, Autoreset::Off);
            step_one(i, a, Autoreset::Off);
        } else {
            throw std::invalid_argument(fmt::format("unknown event '{}'", event));
        }
    }

    // A new episode's log: the generator as it is before the start, and the start given as
    // text (empty: drawn from the generator).
    void open_log(int i, const std::string& start) {
        const auto k = std::size_t(i);
        start_rng_[k] = rng_[k];
        start_text_[k] = start;
        events_[k].clear();  // keeps its capacity: no allocation in a running batch
    }

    void begin(int i, const State& s) {
        const auto k = std::size_t(i);
        state_[k] = s;
        steps[k] = played_[k] = 0;
        ended[k] = 0;
        reward[k] = 0;
        terminated[k] = truncated[k] = success[k] = illegal[k] = 0;
        write(i, obs.data(), obs_id.data());
    }

    bool offered(int i, std::int64_t a) const {
        return mask[std::size_t(i) * std::size_t(action_count()) + std::size_t(a)] != 0;
    }

    void check(int i, std::int64_t a, Autoreset autoreset) const {
        if (ended[std::size_t(i)]) {
            if (autoreset == Autoreset::NextStep) return;  // the action is ignored
            throw std::invalid_argument(
                fmt::format("environment {}: the episode is over; call reset() first", i));
        }
        if (a < 0 || a >= action_count())
            throw std::invalid_argument(fmt::format(
                "environment {}: action {} is out of range 0..{}", i, a, action_count() - 1));
        if (illegal_action() == IllegalAction::Raise && !offered(i, a))
            throw std::invalid_argument(
                fmt::format("environment {}: action {} is not offered here (see "
                            "info['action_mask'], or make the environment with "
                            "illegal_action='penalty' or 'terminate')",
                            i, a));
    }

    // Copy i's step: its action played, or refused by the IllegalAction policy, or (an ended
    // copy under NextStep) a new episode.
    void step_one(int i, std::int64_t a, Autoreset autoreset) {
        const auto k = std::size_t(i);
        if (ended[k]) {  // NextStep: check() let it through
            reset(i);
            return;
        }
        events_[k].push_back({'a', std::uint64_t(a)});
        learn::Step<State> st;
        illegal[k] = !offered(i, a);
        if (illegal[k]) {
            st.next = state_[k];
            st.reward = illegal_reward();
            st.done = illegal_action() == IllegalAction::Terminate;
        } else {
            st = view_.play(domain_, state_[k], int(a), rng_[k]);
        }
        state_[k] = st.next;
        steps[k] = ++played_[k];
        reward[k] = st.reward;
        success[k] = st.success;
        const bool limit = !st.done && max_steps() > 0 && steps[k] >= max_steps();
        truncated[k] = st.truncated || limit;
        terminated[k] = st.done && !st.truncated;
        write(i, obs.data(), obs_id.data());
        if (!st.done && !limit) return;
        if (autoreset == Autoreset::SameStep) {
            write(i, final_obs.data(), final_obs_id.data());
            const std::int32_t length = steps[k];
            const double r = reward[k];
            const std::uint8_t term = terminated[k], trunc = truncated[k], won = success[k],
                               bad = illegal[k];
            reset(i);
            steps[k] = length;  // the ended episode's, reported with this step
            reward[k] = r;
            terminated[k] = term;
            truncated[k] = trunc;
            success[k] = won;
            illegal[k] = bad;
            played_[k] = 0;
        } else {
            ended[k] = 1;
        }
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
    // The running episode of each copy (snapshot()): the generator before its start, the start
    // given as text (empty: drawn), then reseeds ('s') and actions ('a') in order. Apart, so
    // that a step touches only the small events.
    std::vector<learn::Rng> start_rng_;
    std::vector<std::string> start_text_;
    std::vector<std::vector<std::pair<char, std::uint64_t>>> events_;
};

}  // namespace rookie::python
