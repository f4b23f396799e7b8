#pragma once
// A defender that learns (issue 28): rQ-learning for the lone king, over a relational view of
// its own, from the games it plays.
//
// Black's view. Ten predicates of the candidate pool (relations/pool.hpp), chosen for the
// lone king: the edge and the corner it must keep away from, the rook it may attack and
// whether it is guarded or nearer the white king than to it, the opposition, the kings'
// distance, the rook's line and the size of its box (black_relations() lists them). They are
// domain knowledge: defined on every board, symmetric, and never reading the tablebase.
//
//   R-state   the predicates that hold in the black-to-move position (10 bits).
//   R-action  what holds after the move: the predicates in the white-to-move position a king
//             step leads to (10 bits), the paper's "what holds after", for black; taking the
//             rook is one more r-action. Playing one plays one of its moves at random.
//   Value     Q(r-state, r-action): the white moves still to come, discounted by
//             BlackDiscount (0.99) a move, a draw (the rook taken, stalemate) counting
//             DefenderDrawValue = 1 / (1 - 0.99) = 100, what an endless game would; black maximises
//             it. (Undiscounted and capped, values saturate at the cap, where every move ties.)
//
// A second view, `positions`, is the tabular defender: the r-action is the white-to-move
// position itself (by graph id) and the r-state is left out, an afterstate value per
// position.
//
// Learning is one-step Q-learning, bootstrapped through the fifty-move rule (a loop's values
// climb towards DefenderDrawValue, as a draw's), values clamped to [0, DefenderDrawValue]:
//   Q(s, a) += alpha (target - Q(s, a)), target = 1 + 0.99 max_a' Q(s', a') at black's next
//   turn, 1 when white mates, DefenderDrawValue when white stalemates; taking the rook is worth
//   DefenderDrawValue.
// It explores with probability epsilon (a uniformly random legal move); greedy, it plays
// uniformly among the moves whose r-action has the greatest value: a fixed defender that the
// exact evaluator solves (tablebase/evaluate.hpp's DefenderChoice).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "domains/krk/tables.hpp"
#include "relations/pool.hpp"
#include "rl/domain.hpp"
#include "tablebase/evaluate.hpp"

namespace rookie::krk {

inline constexpr int BlackRelationCount = 10;
inline constexpr double BlackDiscount = 0.99;
inline constexpr double DefenderDrawValue =
    100;  // a draw: what an endless game is worth, 1 / (1 - 0.99)

/// Black's relations, in bit order.
[[nodiscard]] const std::array<PoolPredicate, BlackRelationCount>& black_relations();
/// The fingerprint of black's view (its predicates' names): another means another view.
[[nodiscard]] std::string black_view_hash();

enum class DefenderView : std::uint8_t { Relations, Positions };
[[nodiscard]] std::string_view to_string(DefenderView v);

struct DefenderSettings {
    DefenderView view = DefenderView::Relations;
    double alpha = 0.1, epsilon = 0.1;
};

/// Black's relations in every black position and every start of a board's graph, computed
/// once (on every core).
struct DefenderTables {
    std::vector<std::uint16_t> black;  // by black position id: its r-state
    std::vector<std::uint16_t> white;  // by start id: the r-action of a move that leads there
};
template <class Graph>
[[nodiscard]] DefenderTables defender_tables(const Graph& graph);

/// Black's side of the games of the table domain (domain.hpp), when a player other than the
/// built-in defenders replies: it sees every white move (from start w to black position b)
/// and chooses the reply.
class BlackPlayer {
  public:
    static constexpr std::uint32_t NoId = 0xFFFFFFFF;  // the capture of the rook
    virtual ~BlackPlayer() = default;
    virtual void begin_game() {}
    /// Black's reply in b, which white's move from w led to, among `replies` (legal-move
    /// order, NoId the capture).
    [[nodiscard]] virtual std::uint32_t reply(std::uint32_t w, std::uint32_t b,
                                              std::span<const std::uint32_t> replies,
                                              learn::Rng& rng) = 0;
    /// White's move from w to b ended the game: mate, or stalemate.
    virtual void white_ended(std::uint32_t w, std::uint32_t b, bool mated) = 0;
};

class LearnedDefender final : public BlackPlayer {
  public:
    /// A defender that knows nothing yet (every value 0). The tables must outlive it.
    LearnedDefender(const DefenderTables& tables, DefenderSettings settings);

    [[nodiscard]] const DefenderSettings& settings() const { return settings_; }
    /// While learning it explores and updates; otherwise it plays greedily.
    void set_learning(bool on) { learning_ = on; }

    // ---- One game, as the table domain (domain.hpp) plays it ----
    void begin_game() override { last_ = None; }
    [[nodiscard]] std::uint32_t reply(std::uint32_t w, std::uint32_t b,
                                      std::span<const std::uint32_t> replies,
                                      learn::Rng& rng) override;
    void white_ended(std::uint32_t w, std::uint32_t b, bool mated) override;

    // ---- The values ----
    [[nodiscard]] double value(std::uint32_t b, std::uint32_t w) const {
        return w == NoId ? DefenderDrawValue : q_[key(b, w)];
    }
    /// The greedy defender as a fixed one over the graph the tables were computed from.
    template <class Graph>
    [[nodiscard]] DefenderChoice greedy(const Graph& graph) const;
    /// Its values, (key, value) for every value that is not 0, and back (throws
    /// std::invalid_argument for a key out of range or a value outside [0, DefenderDrawValue]).
    [[nodiscard]] std::vector<std::pair<std::uint32_t, double>> values() const;
    void set_values(const std::vector<std::pair<std::uint32_t, double>>& values);
    [[nodiscard]] std::size_t table_size() const { return q_.size(); }

  private:
    static constexpr std::size_t None = ~std::size_t{0};
    [[nodiscard]] std::size_t key(std::uint32_t b, std::uint32_t w) const {
        if (settings_.view == DefenderView::Positions) return w;
        return std::size_t(t_.black[b]) << BlackRelationCount | t_.white[w];
    }
    void learn_towards(double target);

    const DefenderTables& t_;
    DefenderSettings settings_;
    std::vector<double> q_;
    bool learning_ = true;
    std::size_t last_ = None;          // the key of black's last move this game, if it is to learn
    std::vector<std::uint32_t> best_;  // scratch: the replies of greatest value
};

extern template DefenderTables defender_tables(const PositionGraph&);
extern template DefenderTables defender_tables(const sized::SizedGraph&);
extern template DefenderChoice LearnedDefender::greedy(const PositionGraph&) const;
extern template DefenderChoice LearnedDefender::greedy(const sized::SizedGraph&) const;

}  // namespace rookie::krk
