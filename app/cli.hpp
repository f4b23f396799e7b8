#pragma once
// The `rookie` command line: parses argv (CLI11 lives in cli.cpp alone), runs one command and
// returns the process exit code (app/exit_code.hpp).

namespace rookie {

[[nodiscard]] int run_cli(int argc, char** argv);

}  // namespace rookie
