#include "rl/qtable.hpp"

#include <algorithm>
#include <cassert>

namespace rookie::learn {

ActionOrder::ActionOrder(const std::vector<int>& first) {
    std::array<bool, MaxActions> placed{};
    int next = 0;
    for (int a : first) {
        assert(a >= 0 && a < MaxActions && !placed[std::size_t(a)]);
        placed[std::size_t(a)] = true;
        rank_[std::size_t(a)] = std::uint8_t(next++);
    }
    for (int a = 0; a < MaxActions; ++a)
        if (!placed[std::size_t(a)]) rank_[std::size_t(a)] = std::uint8_t(next++);
}

int ActionOrder::first(ActionMask mask) const {
    int best = -1;
    for (ActionMask m = mask; m; m &= m - 1) {
        const int a = std::countr_zero(m);
        if (best < 0 || rank(a) < rank(best)) best = a;
    }
    return best;
}

bool ActionOrder::identity() const {
    for (int a = 0; a < MaxActions; ++a)
        if (rank(a) != a) return false;
    return true;
}

std::vector<int> ActionOrder::sequence(int n) const {
    std::vector<int> out(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) out[std::size_t(a)] = a;
    std::sort(out.begin(), out.end(), [this](int x, int y) { return rank(x) < rank(y); });
    return out;
}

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
    int best = order_.first(applicable);
    if (!row) return best;
    double best_q = row->e[std::size_t(best)].q;
    for (ActionMask m = applicable; m; m &= m - 1) {
        const int a = std::countr_zero(m);
        const double v = row->e[std::size_t(a)].q;
        if (v > best_q || (v == best_q && order_.rank(a) < order_.rank(best))) {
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
    return known ? greedy(s, known) : order_.first(applicable);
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
