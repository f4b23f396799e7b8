#include "tablebase/evaluate.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <exception>
#include <span>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>

#include "board/fen.hpp"
#include "board/index.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"

namespace rookie {

namespace {

constexpr double Tolerance = 1e-10;  // on the estimated error of any value
constexpr int MaxSweeps = 100'000;

// The policy as a sparse matrix: for each start, the black positions it may lead to.
struct Support {
    std::vector<std::uint32_t> begin;
    std::vector<std::uint32_t> to;
    std::vector<double> probability;

    [[nodiscard]] std::size_t size(std::uint32_t w) const { return begin[w + 1] - begin[w]; }
};

// The black positions the white moves of a start lead to, NoId for a move that is not legal
// there: on 8x8 read from the graph's stored moves, on n x n played (the start's legal moves,
// against which each move is checked, generated once).
struct StartTargets {
    const PositionGraph& g;
    std::uint32_t w;
    StartTargets(const PositionGraph& graph, std::uint32_t start, const Position&)
        : g(graph), w(start) {}
    std::uint32_t operator()(Move m) const {
        const auto moves = g.white_moves(w);
        const auto it = std::find(moves.begin(), moves.end(), m);
        if (it == moves.end()) return PositionGraph::NoId;
        return g.white_targets(w)[static_cast<std::size_t>(it - moves.begin())];
    }
};
struct SizedStartTargets {
    const sized::SizedGraph& g;
    const sized::Position& p;
    sized::MoveList legal;
    SizedStartTargets(const sized::SizedGraph& graph, std::uint32_t, const sized::Position& start)
        : g(graph), p(start), legal(legal_moves(start)) {}
    std::uint32_t operator()(sized::Move m) const {
        return legal.contains(m) ? g.id(make_move(p, m)) : sized::SizedGraph::NoId;
    }
};
template <class Graph>
using TargetsOf =
    std::conditional_t<std::is_same_v<Graph, PositionGraph>, StartTargets, SizedStartTargets>;

// The rows of starts [from, to) into s (whose begin already has the first offset): row(w, s)
// appends start w's black positions and probabilities.
template <class Row>
void tabulate_range(std::uint32_t from, std::uint32_t to, const Row& row, Support& s) {
    for (std::uint32_t w = from; w < to; ++w) {
        row(w, s);
        s.begin.push_back(static_cast<std::uint32_t>(s.to.size()));
    }
}

// The sparse matrix of n starts' rows, computed by `threads` threads over consecutive blocks of
// starts (row must then be safe to call concurrently).
template <class Row>
Support tabulate_rows(std::uint32_t n, unsigned threads, const Row& row) {
    threads = std::max(1u, std::min(threads, n / 4096 + 1));
    // Each part's begin holds the ends of its starts' rows (the first part's also the 0 in
    // front); the parts are then appended to the first, their offsets shifted.
    std::vector<Support> parts(threads);
    std::vector<std::exception_ptr> errors(threads);
    auto run = [&](unsigned t) {
        const auto from = static_cast<std::uint32_t>(std::uint64_t{n} * t / threads);
        const auto to = static_cast<std::uint32_t>(std::uint64_t{n} * (t + 1) / threads);
        Support& part = parts[t];
        part.begin.reserve(t == 0 ? n + 1 : to - from);
        if (t == 0) part.begin.push_back(0);
        try {
            tabulate_range(from, to, row, part);
        } catch (...) {
            errors[t] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run, t);
    run(0);
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
    Support s = std::move(parts[0]);
    for (unsigned t = 1; t < threads; ++t) {
        Support& part = parts[t];
        const auto offset = static_cast<std::uint32_t>(s.to.size());
        for (std::uint32_t b : part.begin) s.begin.push_back(offset + b);
        s.to.insert(s.to.end(), part.to.begin(), part.to.end());
        s.probability.insert(s.probability.end(), part.probability.begin(), part.probability.end());
        part = Support{};
    }
    return s;
}

// The policy's row of start w: the black positions its moves lead to, with their probabilities.
template <class Graph, class Distribution, class Policy>
void policy_row(const Graph& g, const Policy& policy, std::uint32_t w, Support& s) {
    thread_local Distribution dist;
    const auto p = g.white_position(w);
    dist.clear();
    policy(p, dist);
    const double total = dist.total_weight();
    if (dist.empty() || !(total > 0))
        throw std::invalid_argument("the policy chose no move in " + to_fen(p));
    const TargetsOf<Graph> target(g, w, p);
    for (const auto& wm : dist) {
        const std::uint32_t b = target(wm.move);
        if (b == PositionGraph::NoId || !(wm.weight >= 0))
            throw std::invalid_argument("the policy chose the illegal move " + to_uci(wm.move) +
                                        " in " + to_fen(p));
        if (wm.weight == 0) continue;
        s.to.push_back(b);
        s.probability.push_back(wm.weight / total);
    }
}

// A position's place in its graph's board index, by which the representative of its class
// under the 8 symmetries is chosen.
std::size_t board_key(const PositionGraph&, const Position& p) {
    return position_index(p);
}
std::size_t board_key(const sized::SizedGraph& g, const sized::Position& p) {
    return g.tablebase().placement_index(p);
}

// The symmetry that takes p to the representative of its class: the image with the least key
// (the identity on ties, so that a representative is its own).
template <class Graph, class P>
Symmetry to_representative(const Graph& g, const P& p) {
    Symmetry best = Symmetry::Identity;
    std::size_t least = board_key(g, p);
    for (Symmetry sym : AllSymmetries) {
        const std::size_t key = board_key(g, transform(sym, p));
        if (key < least) {
            least = key;
            best = sym;
        }
    }
    return best;
}

// The policy as a sparse matrix, its rows computed on `threads` threads (the policy must then
// be safe to call concurrently: the n x n ones are). A symmetric policy is asked only at each
// class's representative: the other starts' rows are its row's images, since the image of a
// move's black position under a symmetry is the position the image move leads to.
template <class Graph, class Distribution, class Policy>
Support tabulate(const Graph& g, const Policy& policy, unsigned threads, PolicySymmetry symmetry) {
    const std::uint32_t n = g.white_count();
    if (symmetry == PolicySymmetry::None)
        return tabulate_rows(n, threads, [&](std::uint32_t w, Support& s) {
            policy_row<Graph, Distribution>(g, policy, w, s);
        });
    std::vector<Symmetry> to_rep(n);  // per start, written by the thread of its block
    const Support rep = tabulate_rows(n, threads, [&](std::uint32_t w, Support& s) {
        const auto p = g.white_position(w);
        to_rep[w] = to_representative(g, p);
        if (to_rep[w] == Symmetry::Identity) policy_row<Graph, Distribution>(g, policy, w, s);
    });
    return tabulate_rows(n, threads, [&](std::uint32_t w, Support& s) {
        const Symmetry sym = to_rep[w];
        const std::uint32_t r =
            sym == Symmetry::Identity ? w : g.id(transform(sym, g.white_position(w)));
        const Symmetry back = inverse(sym);
        for (std::uint32_t k = rep.begin[r]; k < rep.begin[r + 1]; ++k) {
            s.to.push_back(sym == Symmetry::Identity
                               ? rep.to[k]
                               : g.id(transform(back, g.black_position(rep.to[k]))));
            s.probability.push_back(rep.probability[k]);
        }
    });
}

// The chain the evaluator solves, between starts only: w -> the black positions b its policy
// may lead to -> the starts b's king steps reach. Black positions are not nodes of their own:
// each one's value is a function of its successors', computed where a start without a loop
// reads it, and once a sweep for the black positions a cycle's starts reach. Solving the chain
// by strongly connected components, sinks first, is exact for the same reason as solving it
// whole: a component's equations read only its own values and those of components already
// solved, which are final. Most components of a policy that makes progress are one start
// without a loop, solved by one evaluation; only a cycle iterates, and only within itself.
//
// Per component, as the whole-graph method did over everything:
//   1. which of its starts end with probability 1 (in mate, against the optimal defender) —
//      a greatest fixpoint (X: the safe set, never left) around a least one (Y: progress):
//        start in Y  <=>  every policy move stays in X and some move reaches Y;
//        black position in Y  <=>  random: every step stays in X and (it may end now, or
//                                  some step reaches Y); optimal: it is mated, or it cannot
//                                  draw now and every step reaches Y;
//      X starts as everything (without drawing black positions against the optimal defender)
//      and becomes Y until Y stops shrinking. Solved starts outside the component are in X
//      and Y exactly when they end. A start without a loop ends exactly when every black
//      position its policy reaches does.
//   2. Gauss-Seidel value iteration on the expected white moves E (where the game surely ends)
//      and the probability of mate P (least fixpoint from 0); against the optimal defender P
//      is 1 on the starts that end, and black maximises E there, elsewhere minimises P. It
//      stops when the estimated remaining error of every value (the last change times r/(1-r),
//      r the observed contraction rate) is below ComponentTolerance.
//
// The components are found by Pearce's space-efficient variant of Tarjan's algorithm ("A
// space-efficient algorithm for finding strongly connected components", IPL 2016), without
// recursion: one word per start (its DFS index, then its low link, then Done), a stack of the
// starts visited and not yet assigned, and an explicit DFS stack. Tarjan completes components
// in reverse topological order, so each one is solved the moment it is found.

// The errors of the components a value reads add up along the chain of cyclic components
// below it; each stops 100 times below the overall tolerance, so that chains of up to 100
// cyclic components keep every value within it. (The hand-made and DTM-optimal strategies'
// chains have no cycle, the random policy's is one component; a learned policy's chain depth
// is not bounded here, only its effect: a value's error is at most the sum along it.)
constexpr double ComponentTolerance = Tolerance / 100;

template <class Graph>
class ComponentSolver {
  public:
    ComponentSolver(const Graph& g, const Support& s, Defender defender,
                    const DefenderChoice* fixed = nullptr)
        : g_(g),
          s_(s),
          optimal_(defender == Defender::Optimal),
          fixed_(fixed),
          mate_only_(optimal_ || fixed_),
          e_(g.white_count(), 0.0),
          p_(g.white_count(), 0.0),
          good_(g.white_count(), 0),
          index_(g.white_count(), 0),
          black_state_(g.black_count(), 0) {}

    // Solves every component; the results are moved out by the accessors below.
    void run() {
        for (std::uint32_t w = 0; w < g_.white_count(); ++w)
            if (index_[w] == 0) search(w);
    }

    std::vector<double>& expected_moves() { return e_; }
    std::vector<double>& mate_probability() { return p_; }
    [[nodiscard]] bool ends(std::uint32_t w) const { return good_[w] != 0; }
    [[nodiscard]] int sweeps() const { return sweeps_; }
    [[nodiscard]] bool converged() const { return converged_; }

  private:
    static constexpr std::uint32_t Done = 0xFFFFFFFF;      // index_ of a start already solved
    enum : std::uint8_t { InX = 1, InY = 2, Listed = 4 };  // black_state_ during a component

    // A black position that leaves the chain: against the optimal defender a drawing one ends
    // the game (its values are constants), so its steps are no dependency.
    [[nodiscard]] bool drawing(std::uint32_t b) const {
        return g_.black_stalemated(b) || g_.black_can_take_rook(b);
    }
    [[nodiscard]] std::span<const std::uint32_t> steps(std::uint32_t b) const {
        if (optimal_ && drawing(b)) return {};
        return g_.black_targets(b);
    }

    // A fixed defender's choice in b: bit j for its j-th king step, DefenderChoice::Capture
    // for taking the rook; it plays them uniformly. Drawing: it may take the rook, or is
    // stalemated.
    [[nodiscard]] std::uint16_t chosen(std::uint32_t b) const { return fixed_->chosen[b]; }
    [[nodiscard]] bool fixed_drawing(std::uint32_t b) const {
        return g_.black_stalemated(b) || (chosen(b) & DefenderChoice::Capture);
    }
    // Calls f(w) for every king step the fixed defender may play in b; returns how many moves
    // it chooses among (the capture included).
    template <class F>
    int for_chosen(std::uint32_t b, F f) const {
        const auto next = g_.black_targets(b);
        const std::uint16_t c = chosen(b);
        for (std::size_t j = 0; j < next.size(); ++j)
            if (c >> j & 1) f(next[j]);
        return std::popcount(c);
    }

    // One DFS frame: start w, at its k-th policy target and that target's j-th king step.
    struct Frame {
        std::uint32_t w;
        std::uint32_t k;
        std::uint32_t j = 0;
        bool root = true;
        bool loop = false;  // w reaches itself in one white move and one black reply
    };

    // Advances f to its next successor; false when it has none left.
    bool next_successor(Frame& f, std::uint32_t& out) const {
        for (; f.k < s_.begin[f.w + 1]; ++f.k, f.j = 0) {
            const auto next = steps(s_.to[f.k]);
            if (f.j < next.size()) {
                out = next[f.j++];
                return true;
            }
        }
        return false;
    }

    void search(std::uint32_t root) {
        std::vector<Frame>& dfs = dfs_;  // empty between searches; kept for its capacity
        std::uint32_t counter = 1;
        auto visit = [&](std::uint32_t w) {
            index_[w] = counter++;
            dfs.push_back(Frame{w, s_.begin[w]});
        };
        visit(root);
        while (!dfs.empty()) {
            Frame& f = dfs.back();
            std::uint32_t v = 0;
            if (next_successor(f, v)) {
                if (v == f.w) f.loop = true;
                if (index_[v] == 0) {
                    visit(v);  // f is invalidated; its low link is updated on return
                } else if (index_[v] < index_[f.w]) {
                    index_[f.w] = index_[v];
                    f.root = false;
                }
                continue;
            }
            const Frame done = f;
            dfs.pop_back();
            if (done.root) {
                // The starts pushed since done.w was visited form its component.
                std::size_t first = open_.size();
                while (first > 0 && index_[open_[first - 1]] >= index_[done.w]) --first;
                members_.assign(open_.begin() + std::ptrdiff_t(first), open_.end());
                open_.resize(first);
                members_.push_back(done.w);
                solve(members_.size() == 1 && !done.loop);
                for (std::uint32_t m : members_) index_[m] = Done;
            } else {
                open_.push_back(done.w);
            }
            if (!dfs.empty() && index_[done.w] < index_[dfs.back().w]) {
                index_[dfs.back().w] = index_[done.w];
                dfs.back().root = false;
            }
        }
    }

    // ---- Values of black positions, read from the starts they lead to ----

    [[nodiscard]] double black_moves(std::uint32_t b) const {
        if (g_.black_mated(b) || (optimal_ && drawing(b))) return 0;
        if (fixed_) {
            if (g_.black_stalemated(b)) return 0;
            double v = 0;
            const int n = for_chosen(b, [&](std::uint32_t w) { v += e_[w]; });
            return n > 0 ? v / n : 0;
        }
        const auto next = g_.black_targets(b);
        double v = 0;
        if (optimal_) {
            for (std::uint32_t w : next) v = std::max(v, e_[w]);
            return v;
        }
        for (std::uint32_t w : next) v += e_[w];
        const int n = g_.black_move_count(b);
        return n > 0 ? v / n : 0;
    }
    [[nodiscard]] double black_mate(std::uint32_t b) const {
        if (g_.black_mated(b)) return 1;
        if (optimal_ && drawing(b)) return 0;
        if (fixed_) {
            if (g_.black_stalemated(b)) return 0;
            double v = 0;
            const int n = for_chosen(b, [&](std::uint32_t w) { v += p_[w]; });
            return n > 0 ? v / n : 0;
        }
        const auto next = g_.black_targets(b);
        if (optimal_) {
            double v = 1;
            for (std::uint32_t w : next) v = std::min(v, p_[w]);
            return v;
        }
        double v = 0;
        for (std::uint32_t w : next) v += p_[w];
        const int n = g_.black_move_count(b);
        return n > 0 ? v / n : 0;
    }

    // Recomputes start w from the values of the black positions it may lead to, `black(b)`
    // giving {E, P} of b; returns the largest change.
    template <class BlackValues>
    double update(std::uint32_t w, BlackValues black) {
        double ev = 1, pv = 0;
        for (std::uint32_t k = s_.begin[w]; k < s_.begin[w + 1]; ++k) {
            const auto [eb, pb] = black(s_.to[k]);
            ev += s_.probability[k] * eb;
            pv += s_.probability[k] * pb;
        }
        double change = 0;
        if (good_[w]) {
            change = std::abs(ev - e_[w]);
            e_[w] = ev;
        }
        if (!(mate_only_ && good_[w])) {
            change = std::max(change, std::abs(pv - p_[w]));
            p_[w] = pv;
        }
        return change;
    }

    // ---- Which starts end (step 1) ----

    // The values of black position b and whether it ends, when every start its steps reach
    // is solved (a solved start ends exactly when its E is finite): one pass over the steps.
    struct BlackValue {
        double e = 0, p = 0;
        bool ends = true;
    };
    [[nodiscard]] BlackValue black_value(std::uint32_t b) const {
        if (g_.black_mated(b)) return {0, 1, true};
        if (optimal_ && drawing(b)) return {0, 0, false};
        BlackValue v;
        if (fixed_) {
            if (g_.black_stalemated(b)) return {0, 0, false};
            const int n = for_chosen(b, [&](std::uint32_t w) {
                v.e += e_[w];
                v.p += p_[w];
            });
            v.ends = !(chosen(b) & DefenderChoice::Capture) && n > 0 && std::isfinite(v.e);
            if (n > 0) {
                v.e /= n;
                v.p /= n;
            }
            return v;
        }
        const auto next = g_.black_targets(b);
        if (optimal_) {
            v.p = 1;
            v.ends = !next.empty();
            for (std::uint32_t w : next) {
                v.e = std::max(v.e, e_[w]);
                v.p = std::min(v.p, p_[w]);
            }
            v.ends &= std::isfinite(v.e);
            return v;
        }
        for (std::uint32_t w : next) {
            v.e += e_[w];
            v.p += p_[w];
        }
        v.ends = std::isfinite(v.e);
        const int n = g_.black_move_count(b);
        if (n > 0) {
            v.e /= n;
            v.p /= n;
        }
        return v;
    }

    // A start's membership of X and Y: its bits while its component is being solved, and
    // whether it ends once solved.
    [[nodiscard]] bool in_x(std::uint32_t w) const {
        return index_[w] == Done ? good_[w] != 0 : x_bit(w);
    }
    [[nodiscard]] bool in_y(std::uint32_t w) const {
        return index_[w] == Done ? good_[w] != 0 : y_bit(w);
    }
    [[nodiscard]] bool x_bit(std::uint32_t w) const { return good_[w] & InX; }
    [[nodiscard]] bool y_bit(std::uint32_t w) const { return good_[w] & InY; }

    // The nested fixpoint of step 1 over members_ and the black positions they reach.
    void find_ends() {
        blacks_.clear();
        for (std::uint32_t w : members_)
            for (std::uint32_t k = s_.begin[w]; k < s_.begin[w + 1]; ++k) {
                const std::uint32_t b = s_.to[k];
                if (black_state_[b] & Listed) continue;
                black_state_[b] = Listed;
                blacks_.push_back(b);
            }
        std::sort(blacks_.begin(), blacks_.end());
        for (std::uint32_t w : members_) good_[w] = InX;
        for (std::uint32_t b : blacks_)
            black_state_[b] =
                Listed | ((fixed_ ? !fixed_drawing(b) : !optimal_ || !drawing(b)) ? InX : 0);
        auto may_end_now = [&](std::uint32_t b) {
            return g_.black_mated(b) || g_.black_stalemated(b) || g_.black_can_take_rook(b);
        };
        for (;;) {
            // Y from nothing, within X.
            for (std::uint32_t w : members_) good_[w] &= std::uint8_t(~InY);
            for (std::uint32_t b : blacks_) {
                black_state_[b] &= std::uint8_t(~InY);
                if (!(black_state_[b] & InX)) continue;
                if (mate_only_ ? g_.black_mated(b) : may_end_now(b)) {
                    bool safe = true;
                    for (std::uint32_t w : g_.black_targets(b)) safe &= in_x(w);
                    if (safe) black_state_[b] |= InY;
                }
            }
            for (bool changed = true; changed;) {
                changed = false;
                for (std::uint32_t w : members_) {
                    if (y_bit(w) || !x_bit(w)) continue;
                    bool safe = true, progress = false;
                    for (std::uint32_t k = s_.begin[w]; k < s_.begin[w + 1]; ++k) {
                        safe &= (black_state_[s_.to[k]] & InX) != 0;
                        progress |= (black_state_[s_.to[k]] & InY) != 0;
                    }
                    if (safe && progress) {
                        good_[w] |= InY;
                        changed = true;
                    }
                }
                for (std::uint32_t b : blacks_) {
                    if ((black_state_[b] & InY) || !(black_state_[b] & InX)) continue;
                    bool all_safe = true, all_progress = true, some_progress = false;
                    const auto step = [&](std::uint32_t w) {
                        all_safe &= in_x(w);
                        all_progress &= in_y(w);
                        some_progress |= in_y(w);
                    };
                    const auto next = g_.black_targets(b);
                    if (fixed_)
                        for_chosen(b, step);
                    else
                        for (std::uint32_t w : next) step(w);
                    if (optimal_ ? !next.empty() && all_progress : all_safe && some_progress) {
                        black_state_[b] |= InY;
                        changed = true;
                    }
                }
            }
            // X := Y; stop when nothing left X.
            bool same = true;
            for (std::uint32_t w : members_) {
                same &= x_bit(w) == y_bit(w);
                good_[w] = y_bit(w) ? InX : 0;
            }
            for (std::uint32_t b : blacks_) {
                same &= ((black_state_[b] & InX) != 0) == ((black_state_[b] & InY) != 0);
                black_state_[b] = Listed | ((black_state_[b] & InY) ? InX : 0);
            }
            if (same) break;
        }
        for (std::uint32_t b : blacks_) black_state_[b] = 0;
        for (std::uint32_t w : members_) good_[w] = good_[w] ? 1 : 0;
    }

    // Solves the component members_ (`single`: one start without a loop).
    void solve(bool single) {
        if (single) {
            const std::uint32_t w = members_.front();
            bool ends = true;
            double ev = 1, pv = 0;
            for (std::uint32_t k = s_.begin[w]; k < s_.begin[w + 1]; ++k) {
                const BlackValue v = black_value(s_.to[k]);
                ends &= v.ends;
                ev += s_.probability[k] * v.e;
                pv += s_.probability[k] * v.p;
            }
            good_[w] = ends;
            e_[w] = ends ? ev : Infinite;
            p_[w] = mate_only_ && ends ? 1 : pv;
            sweeps_ = std::max(sweeps_, 1);
            return;
        }
        // A cycle: sweeps as the whole-graph method's, black positions first, then starts,
        // each in id order (increasing DTM), until the component's values stop moving.
        std::sort(members_.begin(), members_.end());
        find_ends();
        for (std::uint32_t w : members_) {
            if (!good_[w]) e_[w] = Infinite;
            if (mate_only_ && good_[w]) p_[w] = 1;
        }
        if (slot_.empty()) slot_.assign(g_.black_count(), 0);
        for (std::uint32_t i = 0; i < blacks_.size(); ++i) slot_[blacks_[i]] = i;
        black_e_.assign(blacks_.size(), 0.0);
        black_p_.assign(blacks_.size(), 0.0);
        const auto stored = [&](std::uint32_t b) {
            return std::pair{black_e_[slot_[b]], black_p_[slot_[b]]};
        };
        double previous = 0;
        for (int sweep = 1; sweep <= MaxSweeps; ++sweep) {
            for (std::uint32_t i = 0; i < blacks_.size(); ++i) {
                black_e_[i] = black_moves(blacks_[i]);
                black_p_[i] = black_mate(blacks_[i]);
            }
            double change = 0;
            for (std::uint32_t w : members_) change = std::max(change, update(w, stored));
            const double rate = previous > 0 ? std::min(change / previous, 0.999999) : 0.0;
            previous = change;
            if (change < ComponentTolerance && change * rate / (1 - rate) < ComponentTolerance) {
                sweeps_ = std::max(sweeps_, sweep);
                return;
            }
        }
        sweeps_ = MaxSweeps;
        converged_ = false;
    }

    const Graph& g_;
    const Support& s_;
    const bool optimal_;
    const DefenderChoice* fixed_;       // a fixed defender's choices, or none
    const bool mate_only_;              // only mate ends a start well (optimal or fixed defender)
    std::vector<double> e_, p_;         // per start
    std::vector<std::uint8_t> good_;    // per start: it ends (InX, InY while solving)
    std::vector<std::uint32_t> index_;  // per start: DFS index / low link, then Done
    std::vector<std::uint8_t> black_state_;  // per black position: its bits while solving
    std::vector<Frame> dfs_;                 // the DFS stack
    std::vector<std::uint32_t> open_;        // visited starts not yet in a component
    std::vector<std::uint32_t> members_;     // the component being solved
    std::vector<std::uint32_t> blacks_;
    std::vector<std::uint32_t> slot_;        // per black position: its place in blacks_
    std::vector<double> black_e_, black_p_;  // the values of blacks_ during a sweep      // the
                                             // black positions its policy moves reach
    int sweeps_ = 0;
    bool converged_ = true;
};

std::string_view defender_name(Defender d) {
    switch (d) {
        case Defender::Random:
            return "random";
        case Defender::Optimal:
            return "optimal";
        case Defender::Policy:
            return "policy";
    }
    return "?";
}

template <class Graph, class Distribution, class Policy>
ExactEvaluation evaluate(const Graph& g, const Policy& policy, Defender defender,
                         PolicySymmetry symmetry, unsigned threads = 1,
                         const DefenderChoice* fixed = nullptr) {
    const std::uint32_t nw = g.white_count();
    if (fixed && fixed->chosen.size() != g.black_count())
        throw std::invalid_argument("the defender's choices are not for this board");
    const Support s = tabulate<Graph, Distribution>(g, policy, threads, symmetry);
    ComponentSolver<Graph> solver(g, s, defender, fixed);
    solver.run();

    ExactEvaluation out;
    out.defender = defender;
    out.sweeps = solver.sweeps();
    out.converged = solver.converged();
    out.starts = nw;
    out.expected_moves = std::move(solver.expected_moves());
    const std::vector<double>& e = out.expected_moves;
    const std::vector<double>& p = solver.mate_probability();
    out.draw_probability.resize(nw);
    double sum = 0, sum_sq = 0, draws = 0;
    std::size_t finite = 0;
    for (std::uint32_t w = 0; w < nw; ++w) {
        out.draw_probability[w] = std::clamp(1 - p[w], 0.0, 1.0);
        draws += out.draw_probability[w];
        if (!solver.ends(w)) {
            ++out.forced_draw_starts;
            continue;
        }
        if (out.draw_probability[w] < 1e-9) ++out.mates;
        ++finite;
        sum += e[w];
        sum_sq += e[w] * e[w];
        out.max_white_moves = std::max(out.max_white_moves, e[w]);
    }
    if (finite) {
        out.mean_white_moves = sum / double(finite);
        out.sd_white_moves = std::sqrt(
            std::max(0.0, sum_sq / double(finite) - out.mean_white_moves * out.mean_white_moves));
    }
    out.draw_probability_mean = draws / nw;
    return out;
}

}  // namespace

ExactEvaluation evaluate_exact(const PositionGraph& g, const MovePolicy& policy, Defender defender,
                               PolicySymmetry symmetry) {
    return evaluate<PositionGraph, MoveDistribution>(g, policy, defender, symmetry);
}

ExactEvaluation evaluate_exact(const sized::SizedGraph& g, const SizedMovePolicy& policy,
                               Defender defender, PolicySymmetry symmetry, unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    return evaluate<sized::SizedGraph, SizedMoveDistribution>(g, policy, defender, symmetry,
                                                              threads);
}

ExactEvaluation evaluate_exact(const PositionGraph& g, const MovePolicy& policy,
                               const DefenderChoice& defender, PolicySymmetry symmetry) {
    return evaluate<PositionGraph, MoveDistribution>(g, policy, Defender::Policy, symmetry, 1,
                                                     &defender);
}

ExactEvaluation evaluate_exact(const sized::SizedGraph& g, const SizedMovePolicy& policy,
                               const DefenderChoice& defender, PolicySymmetry symmetry,
                               unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    return evaluate<sized::SizedGraph, SizedMoveDistribution>(g, policy, Defender::Policy, symmetry,
                                                              threads, &defender);
}

SizedMovePolicy sized_random_policy() {
    return [](const sized::Position& p, SizedMoveDistribution& out) {
        for (sized::Move m : legal_moves(p)) out.add(m);
    };
}

SizedMovePolicy sized_tablebase_policy(const sized::SizedTablebase& tb) {
    return [&tb](const sized::Position& p, SizedMoveDistribution& out) {
        for (sized::Move m : tb.best_moves(p)) out.add(m);
    };
}

std::string_view to_string(Defender d) {
    return defender_name(d);
}

std::vector<double> sized_expectimax_values(const sized::SizedGraph& g, int* sweeps) {
    const std::uint32_t nw = g.white_count(), nb = g.black_count();
    auto usable = [&](std::uint32_t b) {
        return !g.black_stalemated(b) && !g.black_can_take_rook(b);
    };
    // Each start's usable targets (a draw is infinitely bad: never chosen).
    std::vector<std::uint64_t> begin{0};
    std::vector<std::uint32_t> to;
    begin.reserve(nw + 1);
    for (std::uint32_t w = 0; w < nw; ++w) {
        const sized::Position p = g.white_position(w);
        for (sized::Move m : legal_moves(p)) {
            const std::uint32_t b = g.id(make_move(p, m));
            if (usable(b)) to.push_back(b);
        }
        begin.push_back(to.size());
    }
    std::vector<double> value(nw, 0.0), black(nb, 0.0);
    int sweep = 1;
    for (; sweep <= MaxSweeps; ++sweep) {
        for (std::uint32_t b = 0; b < nb; ++b) {
            if (g.black_mated(b) || !usable(b)) continue;
            double sum = 0;
            for (std::uint32_t w : g.black_targets(b)) sum += value[w];
            black[b] = sum / g.black_move_count(b);
        }
        double change = 0;
        for (std::uint32_t w = 0; w < nw; ++w) {
            double best = Infinite;
            for (std::uint64_t k = begin[w]; k < begin[w + 1]; ++k)
                best = std::min(best, black[to[k]]);
            const double v = 1 + best;
            change = std::max(change, std::abs(v - value[w]));
            value[w] = v;
        }
        if (change < Tolerance) break;
    }
    if (sweeps) *sweeps = sweep;
    return value;
}

MovePolicy random_policy() {
    return [](const Position& p, MoveDistribution& out) {
        for (Move m : legal_moves(p)) out.add(m);
    };
}

MovePolicy tablebase_policy(const Tablebase& tb) {
    return [&tb](const Position& p, MoveDistribution& out) {
        for (Move m : tb.best_moves(p)) out.add(m);
    };
}

// Minimising expected moves against the random king, with a draw as infinitely bad: white
// only considers moves after which black can neither take the rook nor is stalemated.
//   V(w) = 1 + min over those moves of U(b),   U(b) = 0 if mated, else the mean of V over
// black's replies. Value iteration from 0 converges upward to the optimum.
Expectimax::Expectimax(const PositionGraph& g)
    : graph_(&g), value_(g.white_count(), 0.0), black_value_(g.black_count(), 0.0) {
    auto usable = [&](std::uint32_t b) {
        return !g.black_stalemated(b) && !g.black_can_take_rook(b);
    };
    for (sweeps_ = 1; sweeps_ <= MaxSweeps; ++sweeps_) {
        for (std::uint32_t b = 0; b < g.black_count(); ++b) {
            if (g.black_mated(b) || !usable(b)) continue;
            double sum = 0;
            for (std::uint32_t w : g.black_targets(b)) sum += value_[w];
            black_value_[b] = sum / g.black_move_count(b);
        }
        double change = 0;
        for (std::uint32_t w = 0; w < g.white_count(); ++w) {
            double best = Infinite;
            for (std::uint32_t b : g.white_targets(w))
                if (usable(b)) best = std::min(best, black_value_[b]);
            const double v = 1 + best;
            change = std::max(change, std::abs(v - value_[w]));
            value_[w] = v;
        }
        if (change < Tolerance) break;
    }
}

SizedMovePolicy sized_expectimax_policy(const sized::SizedGraph& g,
                                        const std::vector<double>& values) {
    // Black's value after white's move: 0 when mated, else the mean over its replies (the
    // capture of the rook, a draw, is never chosen: infinite).
    auto black_value = [&g, &values](std::uint32_t b) {
        if (g.black_mated(b)) return 0.0;
        if (g.black_stalemated(b) || g.black_can_take_rook(b)) return Infinite;
        double sum = 0;
        for (std::uint32_t w : g.black_targets(b)) sum += values[w];
        return sum / g.black_move_count(b);
    };
    return [&g, black_value](const sized::Position& p, SizedMoveDistribution& out) {
        const std::uint32_t w = g.id(p);
        const auto moves = legal_moves(p);
        std::array<double, sized::MoveList::Capacity> after{};
        double best = Infinite;
        for (std::size_t k = 0; k < moves.size(); ++k) {
            after[k] = black_value(g.target(w, moves[k]));
            best = std::min(best, after[k]);
        }
        for (std::size_t k = 0; k < moves.size(); ++k)
            if (after[k] <= best + 1e-9) out.add(moves[k]);
    };
}

MovePolicy Expectimax::policy() const {
    return [this](const Position& p, MoveDistribution& out) {
        const PositionGraph& g = *graph_;
        const std::uint32_t w = g.id(p);
        const auto moves = g.white_moves(w);
        const auto targets = g.white_targets(w);
        double best = Infinite;
        for (std::uint32_t b : targets)
            if (!g.black_stalemated(b) && !g.black_can_take_rook(b))
                best = std::min(best, black_value_[b]);
        for (std::size_t k = 0; k < moves.size(); ++k) {
            const std::uint32_t b = targets[k];
            if (!g.black_stalemated(b) && !g.black_can_take_rook(b) &&
                black_value_[b] <= best + 1e-9)
                out.add(moves[k]);
        }
    };
}

}  // namespace rookie
