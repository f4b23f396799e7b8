// `rookie eval`: a KRK strategy exactly over all starts or by the paper's protocol of played
// games, or a grid or taxi policy's greedy steps where it learned or elsewhere. The evaluation
// service (experiments/evaluation.hpp) computes the result; this renders it as text or JSON.

#include <variant>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/json.hpp"
#include "app/refuse.hpp"
#include "experiments/evaluation.hpp"
#include "experiments/evaluation_json.hpp"
#include "experiments/evaluation_text.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

template <class R>
void render(const EvalOptions& o, const R& r) {
    if (o.json)
        print_json(evaluation_json(r));
    else
        fmt::print("{}", evaluation_text(r));
}

}  // namespace

int run_eval(const EvalOptions& o) {
    const Evaluation e = evaluate(o, store::database_path(o.db), o.quiet || o.json);
    if (const auto* refusal = std::get_if<Refusal>(&e)) return refuse("eval", *refusal);
    if (const auto* exact = std::get_if<KrkExactResult>(&e)) {
        render(o, *exact);
        if (!exact->e.converged)
            return fail("eval", ExitCode::Failure, "value iteration did not converge");
        return code(ExitCode::Success);
    }
    if (const auto* protocol = std::get_if<KrkProtocolResult>(&e))
        render(o, *protocol);
    else
        render(o, std::get<GreedyResult>(e));
    return code(ExitCode::Success);
}

}  // namespace rookie
