#include "learner/qtable.hpp"

#include <cassert>

namespace rookie::learn {

QEntry QTable::entry(RStateKey s, int a) const {
    const Row* row = find(s);
    return row && (row->touched >> a & 1) ? row->e[std::size_t(a)] : QEntry{initial_, 0};
}

QEntry& QTable::at(RStateKey s, int a) {
    assert(a >= 0 && a < MaxActions);
    auto [it, fresh] = index_.try_emplace(s, static_cast<std::uint32_t>(rows_.size()));
    if (fresh) {
        rows_.emplace_back();
        rows_.back().e.fill(QEntry{initial_, 0});
    }
    Row& row = rows_[it->second];
    row.touched |= ActionMask{1} << a;
    return row.e[std::size_t(a)];
}

int QTable::greedy(RStateKey s, ActionMask applicable) const {
    if (!applicable) return -1;
    const Row* row = find(s);
    int best = std::countr_zero(applicable);
    if (!row) return best;
    double best_q = row->e[std::size_t(best)].q;
    for (ActionMask m = applicable & (applicable - 1); m; m &= m - 1) {
        const int a = std::countr_zero(m);
        if (row->e[std::size_t(a)].q > best_q) {
            best = a;
            best_q = row->e[std::size_t(a)].q;
        }
    }
    return best;
}

int QTable::greedy_known(RStateKey s, ActionMask applicable) const {
    if (!applicable) return -1;
    const Row* row = find(s);
    ActionMask known = 0;
    if (row)
        for (ActionMask m = applicable & row->touched; m; m &= m - 1)
            if (row->e[std::size_t(std::countr_zero(m))].visits) known |= m & -m;
    return known ? greedy(s, known) : std::countr_zero(applicable);
}

double QTable::best_value(RStateKey s, ActionMask applicable) const {
    return applicable ? value(s, greedy(s, applicable)) : 0.0;
}

bool QTable::seen(RStateKey s) const {
    const Row* row = find(s);
    if (!row) return false;
    for (ActionMask m = row->touched; m; m &= m - 1)
        if (row->e[std::size_t(std::countr_zero(m))].visits) return true;
    return false;
}

std::size_t QTable::pairs() const {
    std::size_t n = 0;
    for (const Row& r : rows_) n += static_cast<std::size_t>(std::popcount(r.touched));
    return n;
}

std::map<std::pair<RStateKey, int>, QEntry> QTable::sorted() const {
    std::map<std::pair<RStateKey, int>, QEntry> out;
    for (const auto& [s, i] : index_)
        for (ActionMask m = rows_[i].touched; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            out[{s, a}] = rows_[i].e[std::size_t(a)];
        }
    return out;
}

}  // namespace rookie::learn
