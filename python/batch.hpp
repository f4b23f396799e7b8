#pragma once
// The environments the Python module steps (docs/python.md): N copies of one domain, stepped
// together in C++ with numpy-shaped buffers in and out, so that the Python side only wraps.
//
// Every copy has its own generator (std::mt19937_64): reseeding copy i and resetting it gives
// the same episode whatever the other copies do. A step is validated for every copy before any
// copy moves, so a bad action changes nothing. Episodes end by the domain (mate, a draw, a
// delivery, the goal) or by a step limit: KRK's fifty-move rule (the domain's own), the grid's
// and the taxi's episode limits (max_steps, counted here). With autoreset a copy whose episode
// ended starts a new one in the same step, its last observation kept in final_observation
// (Gymnasium's vector convention); without it, stepping an ended copy is an error.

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

    /// Reseeds copy i's generator.
    virtual void seed(int i, std::uint64_t seed) = 0;
    /// Starts a new episode in copy i from its generator.
    virtual void reset(int i) = 0;
    /// Starts a new episode in copy i from a start given as text (KRK: a FEN of the board's
    /// size, white to move, the rook on the board). Throws std::invalid_argument, naming what
    /// is wrong, for a bad start or an environment that takes none; nothing changes then.
    virtual void reset_to(int i, const std::string& start) = 0;
    /// One step of every copy; actions[i] is copy i's. Throws std::invalid_argument, naming the
    /// copy and the action, when one is out of range or masked, before any copy moves.
    virtual void step(const std::int64_t* actions, bool autoreset) = 0;
    /// A text picture of copy i's state (a FEN for KRK).
    [[nodiscard]] virtual std::string render(int i) const = 0;
    /// Copy i's r-state key (the relation bits as a number; the state id for Discrete).
    [[nodiscard]] virtual std::uint64_t key(int i) const = 0;

    // The buffers, refreshed by reset and step: observation and final observation bytes
    // (Bits, Planes) or ids (Discrete); the action mask (one byte per action); per copy the
    // reward, terminated, truncated, success, and the steps of the episode so far.
    std::vector<std::uint8_t> obs, final_obs;
    std::vector<std::int64_t> obs_id, final_obs_id;
    std::vector<std::uint8_t> mask;
    std::vector<double> reward;
    std::vector<std::uint8_t> terminated, truncated, success, ended;
    std::vector<std::int32_t> steps;

  protected:
    Batch(int n, int actions, ObsKind kind, std::vector<long> shape, long count, int max_steps);

  private:
    int n_, actions_;
    ObsKind kind_;
    std::vector<long> shape_;
    long size_, count_;
    int max_steps_;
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
[[nodiscard]] std::unique_ptr<Batch> make_grid(int n, int width, int height, bool relational);
/// Taxi-v0: primitive (Taxi-v3's state ids and 6 actions) or relational (8 bits, 14 r-actions).
/// Throws std::invalid_argument for an unknown variant.
[[nodiscard]] std::unique_ptr<Batch> make_taxi(int n, const std::string& variant, bool relational);

}  // namespace rookie::python
