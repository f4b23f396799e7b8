#pragma once
// Skipping a test that cannot run here (a missing oracle, say) so that ctest reports it as
// skipped, never as passed. Catch2 2.13 has no SKIP: skip_test() ends the test process with
// SkipReturnCode, which tests/CMakeLists.txt gives ctest as every test's SKIP_RETURN_CODE.
//
// ctest runs each TEST_CASE in its own process, so only the skipped case ends there. Running a
// whole test program by hand stops at its first skip (exit code 77, "SKIPPED: ..." on stderr);
// pick cases by name to run the others.
//
// With ROOKIE_FAIL_ON_SKIP set (and not "0"), as .ci/run sets it because CI installs every
// dependency, a skip is a failure instead: exit code 1, so ctest and `make test` fail.

#include <cstdlib>
#include <iostream>
#include <string_view>

namespace rookie::testing {

inline constexpr int SkipReturnCode = 77;

/// Says why on stderr ("SKIPPED: why") and exits with SkipReturnCode (1 under
/// ROOKIE_FAIL_ON_SKIP).
[[noreturn]] inline void skip_test(std::string_view why) {
    std::cout.flush();
    std::cerr << "SKIPPED: " << why << std::endl;
    const char* strict = std::getenv("ROOKIE_FAIL_ON_SKIP");
    if (strict != nullptr && *strict != '\0' && std::string_view(strict) != "0") {
        std::cerr << "FAILED: ROOKIE_FAIL_ON_SKIP is set, so a test may not skip" << std::endl;
        std::exit(1);
    }
    std::exit(SkipReturnCode);
}

}  // namespace rookie::testing
