#pragma once
// Flat tabular Q-learning, the baseline: the same learner over primitive states and actions.
//
// A domain that also exposes its primitive view (a state id, the primitive actions applicable
// and a primitive step) is wrapped by FlatView, which models Domain with r-state = primitive
// state and r-action = primitive action; rQ-learning on the view is ordinary Q-learning.

#include "rl/domain.hpp"

namespace rookie::learn {

template <class D>
concept PrimitiveDomain = requires(D& d, const typename D::State& s, int action, Rng& rng) {
    { d.primitive_count() } -> std::convertible_to<int>;
    { d.state_id(s) } -> std::convertible_to<RStateKey>;
    { d.primitive_applicable(s) } -> std::convertible_to<ActionMask>;
    { d.primitive_step(s, action, rng) } -> std::same_as<Step<typename D::State>>;
    { d.start(rng) } -> std::same_as<typename D::State>;
};

template <PrimitiveDomain D>
class FlatView {
  public:
    using State = typename D::State;
    explicit FlatView(D& d) : d_(d) {}
    int action_count() const { return d_.primitive_count(); }
    State start(Rng& rng) { return d_.start(rng); }
    RStateKey rstate(const State& s) const { return d_.state_id(s); }
    ActionMask applicable(const State& s) const { return d_.primitive_applicable(s); }
    Step<State> step(const State& s, int a, Rng& rng) { return d_.primitive_step(s, a, rng); }

  private:
    D& d_;
};

}  // namespace rookie::learn
