# libFuzzer harnesses, one executable each (docs/robustness.md; `make fuzz` runs them).
# Configured with clang and -DROOKIE_FUZZ=ON -DROOKIE_SANITIZE=ON: every rookie library is
# instrumented for coverage through rookie::sanitizers, which all of them link, and only the
# harnesses link libFuzzer's main. Assertions stay on: a failed assert is a finding.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ROOKIE_FUZZ needs clang for libFuzzer (-DCMAKE_CXX_COMPILER=clang++-14)")
endif()
target_compile_options(rookie_sanitizers INTERFACE -fsanitize=fuzzer-no-link -UNDEBUG)

# The UCI and console harnesses drive the UCI engine and the console (rookie::play, play/)
# in-process, as the tests do.

add_custom_target(rookie_fuzzers)
function(rookie_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} rookie::warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(rookie_fuzzers ${name})
endfunction()

rookie_fuzzer(fuzz_fen rookie::board)
rookie_fuzzer(fuzz_move rookie::board)
rookie_fuzzer(fuzz_uci rookie::play)
rookie_fuzzer(fuzz_console rookie::play)
rookie_fuzzer(fuzz_database rookie::store)
