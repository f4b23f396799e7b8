#pragma once
// Runs a shell command and captures its exit code, stdout and stderr (for end-to-end tests of
// the real binary), through rookie's one child-process helper (base/child_process.hpp).

#include <string>

#include "base/child_process.hpp"

namespace rookie::testing {

using rookie::CommandResult;

/// Runs `command` with /bin/sh, stdin from `input`.
CommandResult run_command(const std::string& command, const std::string& input = "");

/// The path of the rookie binary under test, shell-quoted.
std::string rookie_binary();

}  // namespace rookie::testing
