#pragma once
// What a learning domain must provide, so that the learner knows nothing of chess, grids or
// taxis (the Domain concept), and the result of one step.
//
// A domain has primitive states; each state belongs to one r-state (the set of relations that
// hold in it, as a number) and offers a set of applicable r-actions (ids 0..action_count()-1,
// as a bit mask). Taking an r-action means: the domain picks one of its primitive
// instantiations at random, applies it, lets the environment respond, and reports the reward,
// the next state and whether the episode ended. Every random choice comes from the generator
// passed in; there is no global randomness, so a seed fixes an experiment.

#include <concepts>
#include <cstdint>
#include <random>

namespace rookie::learn {

using Rng = std::mt19937_64;
using RStateKey = std::uint64_t;
using ActionMask = std::uint64_t;  // bit a: r-action a is applicable

template <class State>
struct Step {
    double reward = 0;
    State next{};
    bool done = false;
    bool success = false;    // the episode reached its goal (mate, delivery, goal square)
    bool truncated = false;  // done by a step limit (KRK's fifty-move rule), not by the game
};

template <class D>
concept Domain = requires(D& d, const typename D::State& s, int action, Rng& rng) {
    typename D::State;
    { d.action_count() } -> std::convertible_to<int>;
    { d.start(rng) } -> std::same_as<typename D::State>;
    { d.rstate(s) } -> std::convertible_to<RStateKey>;
    { d.applicable(s) } -> std::convertible_to<ActionMask>;
    { d.step(s, action, rng) } -> std::same_as<Step<typename D::State>>;
};

/// The r-actions with at least one primitive instantiation in `s` (`instantiations(s, a)` not
/// empty), as a mask: `applicable` for a domain that lists its instantiations.
template <class D>
[[nodiscard]] ActionMask instantiated_actions(const D& domain, const typename D::State& s) {
    ActionMask mask = 0;
    for (int a = 0; a < domain.action_count(); ++a)
        if (!domain.instantiations(s, a).empty()) mask |= ActionMask{1} << a;
    return mask;
}

}  // namespace rookie::learn
