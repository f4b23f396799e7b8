#include "domains/krk/policies.hpp"

#include "board/fen.hpp"
#include "board/index.hpp"
#include "board/movegen.hpp"
#include "board/sized_notation.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace rookie::krk {

MovePolicy manual_policy() {
    return [](const Position& p, MoveDistribution& out) {
        const Analysis a = analyse(p);
        const RState s = rstate(p, a);
        const int k = manual_choice(p, a, s);
        for (Move m : raction_table()[static_cast<std::size_t>(k)].instantiate(p, a)) out.add(m);
    };
}

SizedMovePolicy sized_manual_policy() {
    return [](const sized::Position& p, SizedMoveDistribution& out) {
        const SizedAnalysis a = analyse(p);
        const RState s = rstate(p, a);
        const int k = manual_choice(p, a, s);
        for (sized::Move m : raction_table()[static_cast<std::size_t>(k)].moves_of(p, a))
            out.add(m);
    };
}

namespace {

// The survey over the legal positions among at(0) .. at(count - 1), white to move: the same
// on every board; a violation's example is the i of its first position.
template <class At>
RSpaceSurvey survey_over(int size, std::uint32_t count, const At& at) {
    RSpaceSurvey out;
    out.size = size;
    // (r-state, r-action) -> positions where it is applicable but has no move, and an example.
    std::map<std::pair<RState, int>, std::pair<long, std::uint32_t>> empty;
    const auto& table = raction_table();
    for (std::uint32_t i = 0; i < count; ++i) {
        const auto p = at(i);
        if (!is_legal(p)) continue;
        ++out.positions;
        const auto a = analyse(p);
        const RState s = rstate(p, a);
        ++out.rstates[s];
        for (int k = 0; k < RActionCount; ++k) {
            const auto& r = table[static_cast<std::size_t>(k)];
            if (applicable(r, s) && r.moves_of(p, a).empty()) {
                auto& e = empty[{s, k}];
                if (e.first++ == 0) e.second = i;
            }
        }
        ++out.manual_use[static_cast<std::size_t>(manual_choice(p, a, s))];
    }
    for (const auto& [s, n] : out.rstates)
        for (const auto& r : table) out.pairs += applicable(r, s);
    out.mean_applicable = out.rstates.empty() ? 0 : double(out.pairs) / double(out.rstates.size());
    for (const auto& [key, value] : empty)
        out.violations.push_back({key.first, key.second, value.first, out.rstates[key.first],
                                  value.second, to_fen(at(value.second))});
    return out;
}

}  // namespace

RSpaceSurvey survey_rspace() {
    // White to move: the first half of the board index.
    return survey_over(8, IndexSize / 2, [](std::uint32_t i) { return position_from_index(i); });
}

RSpaceSurvey survey_rspace(int size) {
    const auto n2 = std::uint32_t(size * size);
    return survey_over(size, n2 * n2 * n2, [size](std::uint32_t i) {
        return sized::placement_at(size, i, Color::White);
    });
}

}  // namespace rookie::krk
