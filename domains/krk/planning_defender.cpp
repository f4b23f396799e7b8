#include "domains/krk/planning_defender.hpp"

#include <algorithm>
#include <random>

#include "board/movegen.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie::krk {

template <class P>
PlanningDefender<P>::PlanningDefender(const BasicKrkTables<P>& tables, double epsilon)
    : t_(tables),
      epsilon_(epsilon),
      seen_(tables.graph().white_count()),
      value_(tables.graph().white_count(), Infinite) {}

template <class P>
void PlanningDefender<P>::observe(std::uint32_t w, std::uint32_t b) {
    auto& s = seen_[w];
    if (std::find(s.begin(), s.end(), b) == s.end()) s.push_back(b);
}

template <class P>
std::uint32_t PlanningDefender<P>::reply(std::uint32_t w, std::uint32_t b,
                                         std::span<const std::uint32_t> replies, learn::Rng& rng) {
    observe(w, b);
    if (std::uniform_real_distribution<double>(0, 1)(rng) < epsilon_)
        return replies[std::uniform_int_distribution<std::size_t>(0, replies.size() - 1)(rng)];
    double best = -1;
    best_.clear();
    for (const std::uint32_t r : replies) {
        const double v = value(r);
        if (v > best) {
            best = v;
            best_.clear();
        }
        if (v == best) best_.push_back(r);
    }
    return best_[std::uniform_int_distribution<std::size_t>(0, best_.size() - 1)(rng)];
}

template <class P>
void PlanningDefender<P>::plan() {
    const auto& g = t_.graph();
    const std::uint32_t n = g.white_count();
    const auto drawing = [&](std::uint32_t b) {
        return g.black_can_take_rook(b) || g.black_stalemated(b);
    };
    // The trap: starts seen where every move seen leads to a draw or to a reply in the trap
    // (a greatest fixpoint, from every start seen).
    std::vector<std::uint8_t> trap(n, 0);
    for (std::uint32_t w = 0; w < n; ++w) trap[w] = !seen_[w].empty();
    const auto kept = [&](std::uint32_t b, const std::vector<std::uint8_t>& in) {
        if (drawing(b)) return true;
        for (const std::uint32_t w2 : g.black_targets(b))
            if (in[w2]) return true;
        return false;
    };
    for (bool changed = true; changed;) {
        changed = false;
        for (std::uint32_t w = 0; w < n; ++w) {
            if (!trap[w]) continue;
            for (const std::uint32_t b : seen_[w])
                if (!kept(b, trap)) {
                    trap[w] = 0;
                    changed = true;
                    break;
                }
        }
    }
    // The way in: starts seen with a move seen to a draw or to a reply on the way (a least
    // fixpoint), ranked by the rounds it takes; values fall with the rank.
    std::vector<std::uint8_t> in = trap;
    std::fill(value_.begin(), value_.end(), 0.0);
    for (std::uint32_t w = 0; w < n; ++w)
        if (trap[w]) value_[w] = 2.0 * n;
    for (std::uint32_t round = 1;; ++round) {
        std::vector<std::uint32_t> added;
        for (std::uint32_t w = 0; w < n; ++w)
            if (!in[w] && std::any_of(seen_[w].begin(), seen_[w].end(),
                                      [&](std::uint32_t b) { return kept(b, in); }))
                added.push_back(w);
        if (added.empty()) break;
        for (const std::uint32_t w : added) {
            in[w] = 1;
            value_[w] = double(n) - round;
        }
    }
}

template <class P>
std::size_t PlanningDefender<P>::starts_seen() const {
    return std::size_t(
        std::count_if(seen_.begin(), seen_.end(), [](const auto& s) { return !s.empty(); }));
}

template <class P>
std::size_t PlanningDefender<P>::moves_seen() const {
    std::size_t n = 0;
    for (const auto& s : seen_) n += s.size();
    return n;
}

template <class P>
DefenderChoice PlanningDefender<P>::greedy() const {
    const auto& g = t_.graph();
    DefenderChoice out;
    out.chosen.assign(g.black_count(), 0);
    for (std::uint32_t b = 0; b < g.black_count(); ++b) {
        if (g.black_mated(b) || g.black_stalemated(b)) continue;
        const auto next = g.black_targets(b);
        if (g.black_can_take_rook(b)) {  // infinite: above every value a start has
            out.chosen[b] = DefenderChoice::Capture;
            continue;
        }
        double best = -1;
        for (const std::uint32_t w : next) best = std::max(best, value_[w]);
        for (std::size_t j = 0; j < next.size(); ++j)
            if (value_[next[j]] == best) out.chosen[b] |= std::uint16_t(1u << j);
    }
    return out;
}

template class PlanningDefender<Position>;
template class PlanningDefender<sized::Position>;

}  // namespace rookie::krk
