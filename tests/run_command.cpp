#include "tests/run_command.hpp"

namespace rookie::testing {

CommandResult run_command(const std::string& command, const std::string& input) {
    return run_shell(command, input);
}

std::string rookie_binary() {
    return std::string("'") + ROOKIE_BINARY + "'";
}

}  // namespace rookie::testing
