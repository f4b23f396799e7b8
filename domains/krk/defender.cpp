#include "domains/krk/defender.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "rl/fingerprint.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie::krk {

namespace {

constexpr std::array<std::string_view, BlackRelationCount> BlackRelationNames = {
    "edge_bk_le_0",   "edge_bk_le_1", "corner_bk_le_1", "d_wr_bk_le_1", "d_wk_wr_le_1",
    "wk_nearer_rook", "opposition",   "d_wk_bk_le_2",   "line_wr_bk",   "box_le_12"};

template <class P>
std::uint16_t view_bits(const P& p) {
    std::uint16_t bits = 0;
    const auto& relations = black_relations();
    for (int i = 0; i < BlackRelationCount; ++i)
        if (holds(relations[std::size_t(i)], p)) bits |= std::uint16_t(1u << i);
    return bits;
}

// f(i) for i in [0, n), on every core.
template <class F>
void on_every_core(std::uint32_t n, const F& f) {
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (std::uint32_t i = t; i < n; i += threads) f(i);
        });
    for (auto& th : pool) th.join();
}

}  // namespace

const std::array<PoolPredicate, BlackRelationCount>& black_relations() {
    static const auto relations = [] {
        std::array<PoolPredicate, BlackRelationCount> out{};
        const auto& pool = predicate_pool();
        for (int i = 0; i < BlackRelationCount; ++i) {
            const auto it = std::find_if(pool.begin(), pool.end(), [&](const PoolPredicate& c) {
                return c.name() == BlackRelationNames[std::size_t(i)];
            });
            if (it == pool.end()) throw std::logic_error("black's view names no pool predicate");
            out[std::size_t(i)] = *it;
        }
        return out;
    }();
    return relations;
}

std::string black_view_hash() {
    std::vector<std::string> names;
    for (const auto& c : black_relations()) names.push_back(c.name());
    return learn::fingerprint(std::vector<std::string_view>(names.begin(), names.end()));
}

std::string_view to_string(DefenderView v) {
    return v == DefenderView::Relations ? "relations" : "positions";
}

template <class Graph>
DefenderTables defender_tables(const Graph& g) {
    DefenderTables t;
    t.black.resize(g.black_count());
    t.white.resize(g.white_count());
    on_every_core(g.black_count(),
                  [&](std::uint32_t b) { t.black[b] = view_bits(g.black_position(b)); });
    on_every_core(g.white_count(),
                  [&](std::uint32_t w) { t.white[w] = view_bits(g.white_position(w)); });
    return t;
}

LearnedDefender::LearnedDefender(const DefenderTables& tables, DefenderSettings settings)
    : t_(tables),
      settings_(settings),
      q_(settings.view == DefenderView::Positions ? tables.white.size()
                                                  : std::size_t{1} << (2 * BlackRelationCount),
         0.0) {}

void LearnedDefender::learn_towards(double target) {
    if (!learning_ || last_ == None) return;
    double& q = q_[last_];
    q = std::clamp(q + settings_.alpha * (std::min(target, DefenderDrawValue) - q), 0.0,
                   DefenderDrawValue);
    last_ = None;
}

void LearnedDefender::white_ended(std::uint32_t, std::uint32_t, bool mated) {
    learn_towards(mated ? 1.0 : DefenderDrawValue);
}

std::uint32_t LearnedDefender::reply(std::uint32_t, std::uint32_t b,
                                     std::span<const std::uint32_t> replies, learn::Rng& rng) {
    double best = -1;
    best_.clear();
    for (std::uint32_t w : replies) {
        const double v = value(b, w);
        if (v > best + 1e-12) {
            best = v;
            best_.clear();
        }
        if (v > best - 1e-12) best_.push_back(w);
    }
    learn_towards(1 + BlackDiscount * best);
    std::uint32_t w = 0;
    if (learning_ && std::uniform_real_distribution<double>(0, 1)(rng) < settings_.epsilon)
        w = replies[std::uniform_int_distribution<std::size_t>(0, replies.size() - 1)(rng)];
    else
        w = best_[std::uniform_int_distribution<std::size_t>(0, best_.size() - 1)(rng)];
    last_ = w == NoId ? None : key(b, w);
    return w;
}

template <class Graph>
DefenderChoice LearnedDefender::greedy(const Graph& g) const {
    if (g.black_count() != t_.black.size() || g.white_count() != t_.white.size())
        throw std::invalid_argument("the defender's tables are not this board's");
    DefenderChoice out;
    out.chosen.assign(g.black_count(), 0);
    for (std::uint32_t b = 0; b < g.black_count(); ++b) {
        if (g.black_mated(b) || g.black_stalemated(b)) continue;
        const auto next = g.black_targets(b);
        double best = g.black_can_take_rook(b) ? DefenderDrawValue : -1;
        for (std::uint32_t w : next) best = std::max(best, value(b, w));
        // Taking the rook is worth DefenderDrawValue, the most any value can be: always among the
        // best.
        std::uint16_t c = g.black_can_take_rook(b) ? DefenderChoice::Capture : 0;
        for (std::size_t j = 0; j < next.size(); ++j)
            if (value(b, next[j]) > best - 1e-12) c |= std::uint16_t(1u << j);
        out.chosen[b] = c;
    }
    return out;
}

std::vector<std::pair<std::uint32_t, double>> LearnedDefender::values() const {
    std::vector<std::pair<std::uint32_t, double>> out;
    for (std::size_t k = 0; k < q_.size(); ++k)
        if (q_[k] != 0) out.emplace_back(std::uint32_t(k), q_[k]);
    return out;
}

void LearnedDefender::set_values(const std::vector<std::pair<std::uint32_t, double>>& values) {
    std::fill(q_.begin(), q_.end(), 0.0);
    for (const auto& [k, v] : values) {
        if (k >= q_.size()) throw std::invalid_argument("a defender value's key is out of range");
        if (!(v >= 0 && v <= DefenderDrawValue))
            throw std::invalid_argument("a defender value is outside [0, 100]");
        q_[k] = v;
    }
}

template DefenderTables defender_tables(const PositionGraph&);
template DefenderTables defender_tables(const sized::SizedGraph&);
template DefenderChoice LearnedDefender::greedy(const PositionGraph&) const;
template DefenderChoice LearnedDefender::greedy(const sized::SizedGraph&) const;

}  // namespace rookie::krk
