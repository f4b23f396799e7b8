#pragma once
// The brute-force checks under the sanitizers. make test runs the suite twice, in Release and
// under address+undefined sanitizers (ROOKIE_SANITIZED, tests/CMakeLists.txt), where code runs
// some ten times slower. The Release run checks every position; under the sanitizers, whose
// point is memory errors and undefined behaviour on the same code paths, the slowest checks
// take one position in SanitizedStride.

namespace rookie::testing {

#ifdef ROOKIE_SANITIZED
inline constexpr long SanitizedStride = 3;
#else
inline constexpr long SanitizedStride = 1;
#endif

}  // namespace rookie::testing
