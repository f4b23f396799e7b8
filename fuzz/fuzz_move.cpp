// libFuzzer harness: the move parsers (board/notation.hpp), UCI and SAN, on arbitrary text.
//
// The first byte picks one of a few positions (either side to move, a capturable rook, K vs K,
// mate, stalemate); the rest is the move text. Every move a parser accepts is legal, and its
// UCI and SAN spellings parse back to the same move.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"

namespace {

using namespace rookie;

constexpr std::array<std::string_view, 8> Fens = {
    "8/8/8/4k3/8/8/8/R3K3 w - - 0 1",   // white to move
    "8/8/8/4k3/8/8/8/R3K3 b - - 0 1",   // black to move
    "8/8/8/8/8/8/1Rk5/K7 b - - 0 1",    // the black king can take the rook
    "k7/8/1K6/8/8/8/8/7R w - - 0 1",    // mate in one
    "k6R/8/1K6/8/8/8/8/8 b - - 0 1",    // checkmated
    "k7/8/K7/8/8/8/8/1R6 b - - 0 1",    // stalemate
    "8/8/8/4k3/8/8/8/4K3 w - - 0 1",    // K vs K
    "7k/8/6K1/8/8/8/8/R7 w - - 99 80",  // the fifty-move clock at its end
};

void check(const Position& p, const Result<Move>& m) {
    if (!m) {
        if (m.error().empty()) std::abort();
        return;
    }
    if (!legal_moves(p).contains(*m)) std::abort();
    const auto uci = parse_uci_move(p, to_uci(*m));
    const auto san = parse_san_move(p, to_san(p, *m));
    if (!uci || *uci != *m || !san || *san != *m) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const Position p = parse_fen(Fens[data[0] % Fens.size()]).value();
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    check(p, parse_uci_move(p, text));
    check(p, parse_san_move(p, text));
    check(p, parse_move(p, text));
    return 0;
}
