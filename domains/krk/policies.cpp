#include "domains/krk/policies.hpp"

#include "board/index.hpp"
#include "board/movegen.hpp"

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

RSpaceSurvey survey_rspace() {
    RSpaceSurvey out;
    // (r-state, r-action) -> positions where it is applicable but has no move, and an example.
    std::map<std::pair<RState, int>, std::pair<long, std::uint32_t>> empty;
    const auto& table = raction_table();
    for (std::uint32_t i = 0; i < IndexSize / 2; ++i) {  // white to move: the first half
        const Position p = position_from_index(i);
        if (!is_legal(p)) continue;
        ++out.positions;
        const Analysis a = analyse(p);
        const RState s = rstate(p, a);
        ++out.rstates[s];
        for (int k = 0; k < RActionCount; ++k) {
            const auto& r = table[static_cast<std::size_t>(k)];
            if (applicable(r, s) && r.instantiate(p, a).empty()) {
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
        out.violations.push_back(
            {key.first, key.second, value.first, out.rstates[key.first], value.second});
    return out;
}

}  // namespace rookie::krk
