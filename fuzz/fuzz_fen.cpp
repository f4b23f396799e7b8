// libFuzzer harness: the FEN parser (board/fen.hpp) on arbitrary bytes.
//
// Whatever the bytes, parsing returns a position or a non-empty error. A position it accepts
// is written back to a FEN that parses to the same position (in both orientations), and its
// legal moves can be generated.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "board/fen.hpp"
#include "board/movegen.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rookie;
    const std::string_view text(reinterpret_cast<const char*>(data), size);

    const auto p = parse_fen(text);
    if (p) {
        const auto again = parse_fen(to_fen(*p));
        if (!again || !(*again == *p)) std::abort();
        static_cast<void>(legal_moves(*p));
    } else if (p.error().empty()) {
        std::abort();
    }

    const auto o = parse_fen_oriented(text);
    if (o) {
        const auto back = parse_fen_oriented(o->original_fen());
        if (!back || !(back->position == o->position) || back->flipped != o->flipped) std::abort();
        if (!o->flipped && !(p && *p == o->position)) std::abort();
    } else if (o.error().empty()) {
        std::abort();
    }
    return 0;
}
