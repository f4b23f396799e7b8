// libFuzzer harness: console play (play/console.hpp) reading arbitrary input, in-process.
//
// The first byte picks the options (the human's colour, rookie's strategy, ASCII or Unicode
// board) and the second the seed of the random start; the rest is what the human types. The
// tablebase and the strategies' context (with the sample database's learned policy, its tables
// and shield) are made once, before the fuzzing. Checked: the console returns at the end of the
// input or at `quit`.

#include <array>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "experiments/strategies.hpp"
#include "fuzz/sample_database.hpp"
#include "play/console.hpp"

namespace {

rookie::StrategyContext& context() {
    static rookie::StrategyContext ctx = [] {
        rookie::StrategyContext c(rookie::fuzzing::solved());
        c.set_policy_source(rookie::fuzzing::make_sample_database(), "");
        return c;
    }();
    return ctx;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // The learned strategy's tables, proof and shield before the fuzzing starts (31 s here
    // under the sanitizers), so that -max_total_time goes to fuzzing.
    static_cast<void>(context().learned_game());
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) return 0;
    constexpr std::array<const char*, 4> Strategies = {"tablebase", "manual", "learned", "random"};
    rookie::ConsoleOptions o;
    o.human_white = (data[0] & 1) == 0;
    o.strategy = Strategies[(data[0] >> 1) & 3];
    o.ascii = (data[0] & 8) != 0;
    o.seed = data[1];
    std::istringstream in(std::string(reinterpret_cast<const char*>(data + 2), size - 2));
    std::ostringstream out;
    rookie::Console<rookie::Position> console(o, rookie::fuzzing::solved(), context(), out);
    console.run(in);
    return 0;
}
