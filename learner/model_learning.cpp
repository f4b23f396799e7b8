#include "learner/model_learning.hpp"

#include <cstring>

namespace rookie::learn {

// The model as bytes, every number little-endian, doubles as their IEEE 754 bits:
//   "RMD1", u32 actions, u32 r-states, u64 transitions, then for each r-state in index order
//   u64 key, u64 tried (a bit per r-action), f64 v, and for each tried r-action a, lowest
//   first: u32 n, f64 reward (the sum), f64 q, u32 k, then k pairs u32 next index, u32 count.
// Pairs never tried hold nothing (n 0, q 0), so they are not written.

namespace {

constexpr std::string_view Magic = "RMD1";

class Writer {
  public:
    void raw(std::string_view s) { out_ += s; }
    void u32(std::uint32_t x) { put(x, 4); }
    void u64(std::uint64_t x) { put(x, 8); }
    void f64(double x) { put(std::bit_cast<std::uint64_t>(x), 8); }
    [[nodiscard]] std::string take() { return std::move(out_); }

  private:
    void put(std::uint64_t x, int bytes) {
        for (int i = 0; i < bytes; ++i) out_ += static_cast<char>((x >> (8 * i)) & 0xFF);
    }
    std::string out_;
};

class Reader {
  public:
    explicit Reader(std::string_view in) : in_(in) {}
    bool raw(std::string_view expected) {
        if (in_.substr(0, expected.size()) != expected) return false;
        in_.remove_prefix(expected.size());
        return true;
    }
    bool u32(std::uint32_t& x) {
        std::uint64_t v = 0;
        if (!get(v, 4)) return false;
        x = static_cast<std::uint32_t>(v);
        return true;
    }
    bool u64(std::uint64_t& x) { return get(x, 8); }
    bool f64(double& x) {
        std::uint64_t v = 0;
        if (!get(v, 8)) return false;
        x = std::bit_cast<double>(v);
        return true;
    }
    [[nodiscard]] bool done() const { return in_.empty(); }
    [[nodiscard]] std::size_t left() const { return in_.size(); }

  private:
    bool get(std::uint64_t& x, int bytes) {
        if (in_.size() < std::size_t(bytes)) return false;
        x = 0;
        for (int i = 0; i < bytes; ++i)
            x |= std::uint64_t(static_cast<unsigned char>(in_[std::size_t(i)])) << (8 * i);
        in_.remove_prefix(std::size_t(bytes));
        return true;
    }
    std::string_view in_;
};

}  // namespace

std::string RModel::to_bytes() const {
    Writer w;
    w.raw(Magic);
    w.u32(static_cast<std::uint32_t>(actions_));
    w.u32(static_cast<std::uint32_t>(keys_.size()));
    w.u64(transitions_);
    for (std::uint32_t s = 0; s < keys_.size(); ++s) {
        w.u64(keys_[s]);
        w.u64(tried_[s]);
        w.f64(v_[s]);
        for (ActionMask m = tried_[s]; m; m &= m - 1) {
            const int a = std::countr_zero(m);
            const Pair& p = pairs_[at(s, a)];
            w.u32(p.n);
            w.f64(p.reward);
            w.f64(q_[at(s, a)]);
            w.u32(static_cast<std::uint32_t>(p.next.size()));
            for (const auto& [j, c] : p.next) {
                w.u32(j);
                w.u32(c);
            }
        }
    }
    return w.take();
}

std::optional<RModel> RModel::from_bytes(std::string_view bytes, ActionOrder order) {
    Reader r(bytes);
    std::uint32_t stored_actions = 0, count = 0;
    std::uint64_t transitions = 0;
    if (!r.raw(Magic) || !r.u32(stored_actions) || !r.u32(count) || !r.u64(transitions))
        return std::nullopt;
    if (stored_actions < 1 || stored_actions > 64) return std::nullopt;
    const int actions = static_cast<int>(stored_actions);
    // Each r-state takes at least 24 bytes: a count beyond that is not a model.
    if (count > r.left() / 24) return std::nullopt;
    const ActionMask all = actions == 64 ? ~ActionMask{0} : (ActionMask{1} << actions) - 1;
    RModel m(actions, order);
    for (std::uint32_t s = 0; s < count; ++s) {
        std::uint64_t key = 0, tried = 0;
        double v = 0;
        if (!r.u64(key) || !r.u64(tried) || !r.f64(v) || (tried & ~all)) return std::nullopt;
        if (m.index(key) != s) return std::nullopt;  // a key twice
        m.tried_[s] = tried;
        m.v_[s] = v;
        for (ActionMask t = tried; t; t &= t - 1) {
            const int a = std::countr_zero(t);
            Pair& p = m.pairs_[m.at(s, a)];
            std::uint32_t next = 0;
            if (!r.u32(p.n) || !r.f64(p.reward) || !r.f64(m.q_[m.at(s, a)]) || !r.u32(next) ||
                p.n == 0 || next > r.left() / 8)
                return std::nullopt;
            p.next.resize(next);
            for (auto& [j, c] : p.next)
                if (!r.u32(j) || !r.u32(c) || j >= count) return std::nullopt;
        }
    }
    if (!r.done()) return std::nullopt;
    m.transitions_ = transitions;
    return m;
}

}  // namespace rookie::learn
