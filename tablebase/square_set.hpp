#pragma once
// The square sets of the retrograde solver (retrograde.hpp): all the black king's squares of one
// placement of the white pieces as one set, bit i for the square of index i.
//
//   board    set            square index          Stride
//   8 x 8    Bitboard       8 * rank + file       8    (board/bitboard.hpp)
//   n x n    SquareSet256   16 * rank + file      16   (board/sized.hpp), 3 <= n <= 16
//
// Both offer &, |, ~, &=, |= and the shifts << and >> by 0 < k < 64 (bits move to higher /
// lower indices), and the free functions any(s), square_set<Set>(i) and for_each_index(s, f),
// which are all the solver uses: the algorithm is written once over them.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "board/bitboard.hpp"

namespace rookie {

/// 256 bits as four words, word k holding indices 64k .. 64k + 63.
class SquareSet256 {
  public:
    constexpr SquareSet256() = default;

    constexpr SquareSet256& operator&=(const SquareSet256& o) {
        for (std::size_t k = 0; k < 4; ++k) w_[k] &= o.w_[k];
        return *this;
    }
    constexpr SquareSet256& operator|=(const SquareSet256& o) {
        for (std::size_t k = 0; k < 4; ++k) w_[k] |= o.w_[k];
        return *this;
    }
    friend constexpr SquareSet256 operator&(SquareSet256 a, const SquareSet256& b) {
        return a &= b;
    }
    friend constexpr SquareSet256 operator|(SquareSet256 a, const SquareSet256& b) {
        return a |= b;
    }
    friend constexpr SquareSet256 operator~(SquareSet256 a) {
        for (auto& x : a.w_) x = ~x;
        return a;
    }
    /// Bits move to indices k higher (0 < k < 64); those past 255 are lost.
    friend constexpr SquareSet256 operator<<(const SquareSet256& a, int k) {
        SquareSet256 r;
        for (std::size_t i = 4; i-- > 0;)
            r.w_[i] = a.w_[i] << k | (i ? a.w_[i - 1] >> (64 - k) : 0);
        return r;
    }
    /// Bits move to indices k lower (0 < k < 64); those below 0 are lost.
    friend constexpr SquareSet256 operator>>(const SquareSet256& a, int k) {
        SquareSet256 r;
        for (std::size_t i = 0; i < 4; ++i)
            r.w_[i] = a.w_[i] >> k | (i < 3 ? a.w_[i + 1] << (64 - k) : 0);
        return r;
    }
    constexpr bool operator==(const SquareSet256&) const = default;

    [[nodiscard]] constexpr bool any() const { return (w_[0] | w_[1] | w_[2] | w_[3]) != 0; }
    [[nodiscard]] constexpr std::uint64_t word(std::size_t k) const { return w_[k]; }
    constexpr void insert(int i) {
        w_[static_cast<std::size_t>(i >> 6)] |= std::uint64_t{1} << (i & 63);
    }

  private:
    std::array<std::uint64_t, 4> w_{};
};

/// Squares per rank of a set's index: 8 for a Bitboard, 16 for SquareSet256.
template <class Set>
inline constexpr int Stride = 0;
template <>
inline constexpr int Stride<Bitboard> = 8;
template <>
inline constexpr int Stride<SquareSet256> = 16;

[[nodiscard]] constexpr bool any(Bitboard s) {
    return s != 0;
}
[[nodiscard]] constexpr bool any(const SquareSet256& s) {
    return s.any();
}

/// The set of the one index i.
template <class Set>
[[nodiscard]] constexpr Set square_set(int i) {
    if constexpr (std::is_same_v<Set, Bitboard>) {
        return Bitboard{1} << i;
    } else {
        Set s;
        s.insert(i);
        return s;
    }
}

/// f(i) for each index i of the set, lowest first.
template <class F>
constexpr void for_each_index(Bitboard s, F&& f) {
    for (; s; s &= s - 1) f(std::countr_zero(s));
}
template <class F>
constexpr void for_each_index(const SquareSet256& s, F&& f) {
    for (std::size_t k = 0; k < 4; ++k)
        for (std::uint64_t x = s.word(k); x; x &= x - 1)
            f(static_cast<int>(k * 64) + std::countr_zero(x));
}

}  // namespace rookie
