#pragma once
// The brute-force checks under the sanitizers. make test runs the suite twice, in Release and
// under address+undefined sanitizers (ROOKIE_SANITIZED, tests/CMakeLists.txt), where code runs
// some three to ten times slower. The Release run checks everything; under the sanitizers, whose
// point is memory errors and undefined behaviour on the same code paths, the slowest checks
// take one position (start, seed) in SanitizedStride, or less work as each one says.

namespace rookie::testing {

#ifdef ROOKIE_SANITIZED
inline constexpr bool Sanitized = true;
inline constexpr long SanitizedStride = 5;
#else
inline constexpr bool Sanitized = false;
inline constexpr long SanitizedStride = 1;
#endif

}  // namespace rookie::testing
