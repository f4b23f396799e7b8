#pragma once
// The exit codes of every rookie command (docs/cli.md).

namespace rookie {

enum class ExitCode : int {
    Success = 0,
    Failure = 1,       // a runtime failure
    Usage = 2,         // bad flags or arguments
    Data = 3,          // bad input data (FEN, files, databases)
    Verification = 4,  // a verification or cross-check failed
    Interrupted = 130,
};

[[nodiscard]] constexpr int code(ExitCode e) {
    return static_cast<int>(e);
}

}  // namespace rookie
