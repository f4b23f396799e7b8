#pragma once
// The environments the Python module steps (docs/python.md): N copies of one domain, stepped
// together in C++ with numpy-shaped buffers in and out, so that the Python side only wraps.
//
// Every copy has its own generator (std::mt19937_64): reseeding copy i and resetting it gives
// the same episode whatever the other copies do. A step is validated for every copy before any
// copy moves, so a bad action changes nothing. Episodes end by the domain (mate, a draw, a
// delivery, the goal) or by a step limit: KRK's fifty-move rule (the domain's own), the grid's
// and the taxi's episode limits (max_steps, counted here).
//
// Autoreset (Gymnasium's vector modes): SameStep starts a copy whose episode ended a new one in
// the same step, its last observation kept in final_obs; NextStep starts it at the copy's next
// step, whose action is ignored (reward 0, neither terminated nor truncated); Off makes stepping
// an ended copy an error.
//
// An action in range that the state does not offer (outside the mask) is handled by the batch's
// IllegalAction policy: Raise refuses the step (nothing moves), Penalty leaves the state as it
// is and gives the domain's penalty reward, Terminate ends the episode (terminated) with that
// reward. Either way the step counts towards the episode's step limit and `illegal` is set.
//
// Snapshots: every copy keeps the log of its running episode (its generator's state before the
// start, the start, reseeds and actions); restore() replays a log, so a copy is copied or
// pickled as a few lines of text, whatever its domain's state is.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rl/domain.hpp"

namespace rookie::python {

/// How an observation is laid out: relation bits (0/1 bytes), one integer state id, or piece
/// planes (0/1 bytes, planes x n x n).
enum class ObsKind { Bits, Discrete, Planes };

/// What a step does with an action in range that the state does not offer (see above).
enum class IllegalAction { Raise, Penalty, Terminate };

/// When a copy whose episode ended starts the next one (see above).
enum class Autoreset { Off, SameStep, NextStep };

class Batch {
  public:
    virtual ~Batch() = default;

    [[nodiscard]] int num_envs() const { return n_; }
    [[nodiscard]] int action_count() const { return actions_; }
    [[nodiscard]] ObsKind obs_kind() const { return kind_; }
    /// The shape of one copy's observation ({} for a Discrete id).
    [[nodiscard]] const std::vector<long>& obs_shape() const { return shape_; }
    [[nodiscard]] long obs_size() const { return size_; }
    /// The number of distinct Discrete observations (0 otherwise).
    [[nodiscard]] long obs_count() const { return count_; }
    [[nodiscard]] int max_steps() const { return max_steps_; }
    [[nodiscard]] IllegalAction illegal_action() const { return illegal_action_; }
    /// The reward of an action outside the mask under Penalty and Terminate.
    [[nodiscard]] double illegal_reward() const { return illegal_reward_; }
    void set_illegal_action(IllegalAction policy) { illegal_action_ = policy; }

    /// Reseeds copy i's generator.
    virtual void seed(int i, std::uint64_t seed) = 0;
    /// Starts a new episode in copy i from its generator.
    virtual void reset(int i) = 0;
    /// Starts a new episode in copy i from a start given as text (KRK: a FEN of the board's
    /// size, white to move, the rook on the board; grid and taxi: a state id, decimal). Throws
    /// std::invalid_argument, naming what is wrong, for a bad start; nothing changes then.
    virtual void reset_to(int i, const std::string& start) = 0;
    /// One step of every copy; actions[i] is copy i's. Throws std::invalid_argument, naming the
    /// copy and the action, when one is out of range, or outside the mask under Raise, or a copy
    /// has ended under Autoreset::Off, before any copy moves.
    virtual void step(const std::int64_t* actions, Autoreset autoreset) = 0;
    /// Copy i's running episode as text (one event a line), for restore().
    [[nodiscard]] virtual std::string snapshot(int i) const = 0;
    /// Replays a snapshot() of a batch made with the same options into copy i: its state,
    /// generator, step count and buffers become the snapshotted copy's. Throws
    /// std::invalid_argument for text that is not a snapshot; copy i is then reset.
    virtual void restore(int i, const std::string& snapshot) = 0;
    /// A text picture of copy i's state (a FEN for KRK).
    [[nodiscard]] virtual std::string render(int i) const = 0;
    /// Copy i's r-state key (the relation bits as a number; the state id for Discrete).
    [[nodiscard]] virtual std::uint64_t key(int i) const = 0;

    // The buffers, refreshed by reset and step: observation and final observation bytes
    // (Bits, Planes) or ids (Discrete); the action mask (one byte per action); per copy the
    // reward, terminated, truncated, success, illegal (the action was outside the mask), and
    // the steps of the episode so far.
    std::vector<std::uint8_t> obs, final_obs;
    std::vector<std::int64_t> obs_id, final_obs_id;
    std::vector<std::uint8_t> mask;
    std::vector<double> reward;
    std::vector<std::uint8_t> terminated, truncated, success, illegal, ended;
    std::vector<std::int32_t> steps;

  protected:
    Batch(int n, int actions, ObsKind kind, std::vector<long> shape, long count, int max_steps,
          double illegal_reward);

  private:
    int n_, actions_;
    ObsKind kind_;
    std::vector<long> shape_;
    long size_, count_;
    int max_steps_;
    IllegalAction illegal_action_ = IllegalAction::Raise;
    double illegal_reward_;
};

struct KrkOptions {
    bool board = false;  // observation "board" (planes, 2 n^2 move actions), else "relational"
    bool optimal_defender = false;
    int size = 8;  // the n x n board, sized::MinSize..sized::MaxSize
    /// false: the 8x8 board played through the n x n code (the tests' oracle at n = 8).
    bool tables = true;
};

/// KRK-v0 on the n x n board. On 8x8 the shared KRK tables (krk_context.hpp) are built on first
/// use, about a second; on n x n the board's tablebase (under a second on 16 x 16), and the
/// relations are computed as the episode goes. Throws std::invalid_argument for a size out of
/// range.
[[nodiscard]] std::unique_ptr<Batch> make_krk(int n, KrkOptions options);
/// Grid-v0: primitive (state ids, the 4 moves) or relational (2 relation bits, 2 r-actions).
/// A start is a state id (agent * W H + goal) with the agent off the goal.
[[nodiscard]] std::unique_ptr<Batch> make_grid(int n, int width, int height, bool relational);
/// Taxi-v0: primitive (Taxi-v3's state ids and 6 actions) or relational (8 bits, 14 r-actions).
/// A start is a state id whose passenger is not already at the destination. Throws
/// std::invalid_argument for an unknown variant.
[[nodiscard]] std::unique_ptr<Batch> make_taxi(int n, const std::string& variant, bool relational);

}  // namespace rookie::python
