#pragma once
// Runs a shell command and captures its exit code, stdout and stderr (for end-to-end tests of
// the real binary).

#include <string>

namespace rookie::testing {

struct CommandResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

/// Runs `command` with /bin/sh, stdin from `input`.
CommandResult run_command(const std::string& command, const std::string& input = "");

/// The path of the rookie binary under test, shell-quoted.
std::string rookie_binary();

}  // namespace rookie::testing
