#pragma once
// Where every command prints a service's refusal: one line on stderr, "rookie COMMAND: why",
// and the exit code of its kind (usage 2, data 3, interrupted 128 + the signal).

#include <string_view>

#include "app/exit_code.hpp"
#include "experiments/refusal.hpp"

namespace rookie {

[[nodiscard]] int refuse(std::string_view command, const Refusal& r);

/// A command's own refusal, in the same form: "rookie COMMAND: message", and `exit`'s code.
[[nodiscard]] int fail(std::string_view command, ExitCode exit, std::string_view message);

}  // namespace rookie
