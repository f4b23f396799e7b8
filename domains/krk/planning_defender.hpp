#pragma once
// A defender that learns a model of white from the games and plans on it (issue 28): the
// second learned defender, over positions.
//
// The model is what the games showed: for every start, the black positions white's moves led
// to. Planning, over that model and black's own legal moves (the rules):
//   the trap  the starts seen from which every move seen leads to a position where black can
//             draw (take the rook; stalemate) or reply into the trap again: a greatest
//             fixpoint, where black keeps the game from mate for ever;
//   the way   the starts seen with some move seen to a draw or to a reply into the trap, or
//             onto the way: a least fixpoint, ranked by the rounds it took.
// Values: the trap highest, then the way, falling with its rank, then 0 (a start it never
// saw counts as one where white mates: it knows nothing there). Greedy, the defender plays a
// reply of greatest value (taking the rook highest of all), uniformly among ties; exploring,
// with probability epsilon, any legal move. Where white has moves it never showed, a trap
// may not be one, and the games correct the model.
//
// It learns from played games only: its model is the moves it saw, and plan() is planning on
// that model, with no tablebase and no evaluator.

#include <cstdint>
#include <span>
#include <vector>

#include "domains/krk/defender.hpp"
#include "domains/krk/tables.hpp"

namespace rookie::krk {

template <class P>
class PlanningDefender final : public BlackPlayer {
  public:
    PlanningDefender(const BasicKrkTables<P>& tables, double epsilon);

    void begin_game() override {}
    [[nodiscard]] std::uint32_t reply(std::uint32_t w, std::uint32_t b,
                                      std::span<const std::uint32_t> replies,
                                      learn::Rng& rng) override;
    void white_ended(std::uint32_t w, std::uint32_t b, bool) override { observe(w, b); }

    /// Plans on the model (a few passes over the starts).
    void plan();
    /// Forgets what white was seen to play from the starts `forget(w)` names (white's play
    /// there has changed).
    template <class Forget>
    void forget(const Forget& f) {
        for (std::uint32_t w = 0; w < seen_.size(); ++w)
            if (f(w)) seen_[w].clear();
    }
    /// Starts the model has seen white move from, and the moves seen in all.
    [[nodiscard]] std::size_t starts_seen() const;
    [[nodiscard]] std::size_t moves_seen() const;
    /// The greedy defender as a fixed one over the tables' graph.
    [[nodiscard]] DefenderChoice greedy() const;

  private:
    void observe(std::uint32_t w, std::uint32_t b);
    [[nodiscard]] double value(std::uint32_t w) const { return w == NoId ? Infinite : value_[w]; }

    const BasicKrkTables<P>& t_;
    double epsilon_;
    std::vector<std::vector<std::uint32_t>> seen_;  // per start: the black positions white reached
    std::vector<double> value_;                     // per start, from the last plan()
    std::vector<std::uint32_t> best_;               // scratch
};

extern template class PlanningDefender<Position>;
extern template class PlanningDefender<sized::Position>;

}  // namespace rookie::krk
