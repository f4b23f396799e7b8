include(Catch)

# Shared test helpers: random legal positions, naive move generators of both boards, running the
# binary.
add_library(rookie_testing STATIC random_positions.cpp naive_movegen.cpp sized_naive_movegen.cpp
                                  run_command.cpp)
target_include_directories(rookie_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rookie_testing PUBLIC rookie::board rookie::bench PRIVATE rookie::warnings)
target_compile_definitions(rookie_testing PRIVATE ROOKIE_BINARY="$<TARGET_FILE:rookie>")

# rookie_test(name prefix [RUNS_ROOKIE] [DRIVER] [SOURCE_DIR] [TIMEOUT seconds] [COST n] sources...
# [LIBS libs...]): one ctest per TEST_CASE, named prefix.<test case>, and exit code 77
# (tests/skip.hpp) counts as skipped. RUNS_ROOKIE: the tests run the rookie binary (built first,
# its path in ROOKIE_BINARY_PATH); DRIVER: their work is done by that binary, so their own code
# compiles at -O0 (under the sanitizers test_cli.cpp took 14 s instead of 33 s at -O1; the binary
# keeps its optimisation); COST: ctest starts cases of a higher cost first (a clean checkout has no
# timings of its own), so that the slowest ones do not run alone at the end; SOURCE_DIR: they
# read the source tree (ROOKIE_SOURCE_DIR); LIBS: the libraries they test. Each case has a
# timeout: 300 s, or TIMEOUT for programs with slower cases. Measured on 2 shared cores, ctest
# -j2, the slowest case of each program took at most 110 s in Release, under ASan and (uci.*)
# under TSan, except report's (180 s under ASan) and relations' brute-force check (71 s Release
# when it took 230 s under ASan: 900); cli, robustness and report get 600.
function(rookie_test name prefix)
  cmake_parse_arguments(PARSE_ARGV 2 arg "RUNS_ROOKIE;DRIVER;SOURCE_DIR" "TIMEOUT;COST" "LIBS")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  if(ROOKIE_SANITIZE)
    # The brute-force checks sample their positions under the sanitizers (tests/sanitized.hpp).
    target_compile_definitions(${name} PRIVATE ROOKIE_SANITIZED=1)
  endif()
  if(arg_DRIVER)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  if(arg_RUNS_ROOKIE)
    target_compile_definitions(${name} PRIVATE ROOKIE_BINARY_PATH="$<TARGET_FILE:rookie>")
    add_dependencies(${name} rookie)
  endif()
  if(arg_SOURCE_DIR)
    target_compile_definitions(${name} PRIVATE ROOKIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  target_link_libraries(${name} PRIVATE ${arg_LIBS} rookie_testing rookie::board rookie::bench
                                        Catch2::Catch2WithMain rookie::warnings)
  if(NOT arg_COST)
    set(arg_COST 0)
  endif()
  # --warn NoTests: a name that matches no test (a ; in it, say) fails instead of passing.
  catch_discover_tests(${name} TEST_PREFIX "${prefix}." EXTRA_ARGS --warn NoTests
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${arg_TIMEOUT} COST ${arg_COST})
endfunction()

rookie_test(test_board board
  test_square.cpp test_attacks.cpp test_movegen.cpp test_fen.cpp test_notation.cpp
  test_perft.cpp test_index.cpp)
rookie_test(test_oracles oracle test_stockfish.cpp)
rookie_test(test_tablebase tablebase SOURCE_DIR
  test_tablebase.cpp test_evaluate.cpp LIBS rookie::tablebase rookie::gaviota rookie::krk)
rookie_test(test_relations relations TIMEOUT 900
  test_relations.cpp test_ractions.cpp LIBS rookie::krk)
rookie_test(test_learner learner test_learner.cpp LIBS rookie::krk rookie::learner)
rookie_test(test_shield shield test_shield.cpp LIBS rookie::krk rookie::learner)
rookie_test(test_uci uci RUNS_ROOKIE DRIVER test_uci.cpp LIBS rookie::tablebase rookie::store rookie::krk)
rookie_test(test_store store test_store.cpp LIBS rookie::store rookie::tablebase)
rookie_test(test_cli cli RUNS_ROOKIE DRIVER SOURCE_DIR TIMEOUT 600 COST 10 test_cli.cpp)
rookie_test(test_robustness robustness RUNS_ROOKIE DRIVER SOURCE_DIR TIMEOUT 600 test_robustness.cpp
  LIBS rookie::store rookie::tablebase)
rookie_test(test_domains domains RUNS_ROOKIE SOURCE_DIR test_domains.cpp
  LIBS rookie::grid rookie::taxi rookie::learner)
rookie_test(test_plot plot test_plot.cpp LIBS rookie::plot)
rookie_test(test_report report RUNS_ROOKIE DRIVER TIMEOUT 600 COST 100 test_report.cpp
  LIBS rookie::store)
rookie_test(test_experiments experiments test_experiments.cpp
  LIBS rookie::experiments rookie::store)
rookie_test(test_ladder ladder test_ladder.cpp LIBS rookie::experiments rookie::store)
rookie_test(test_services services test_services.cpp LIBS rookie::experiments rookie::store)
rookie_test(test_probe_service probe_service test_probe_service.cpp
  LIBS rookie::experiments rookie::store)
rookie_test(test_selfplay selfplay test_selfplay.cpp test_front.cpp LIBS rookie::experiments rookie::store)
rookie_test(test_demo_sweep demo_sweep test_demo_sweep.cpp
  LIBS rookie::experiments rookie::store)
rookie_test(test_serve serve RUNS_ROOKIE DRIVER test_serve.cpp LIBS rookie::serve rookie::httplib)

# The page of `rookie serve` in Debian's chromium, headless (issue 30): a FEN, the move table
# against /standard, a game to mate, 10x10, screenshots in build/page/. Not under the sanitizers:
# it tests the page, and test_serve the server under them.
if(NOT ROOKIE_SANITIZE)
  add_test(NAME serve.page COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_page.py
                                   --rookie $<TARGET_FILE:rookie> --out ${CMAKE_BINARY_DIR}/page)
  set_tests_properties(serve.page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The command layer's shape (issue 26): no function in app/ or experiments/ over 60 lines, no
# app/*_command.cpp over 150 lines, app/ at most 3,000 lines. The script says what is over.
add_test(NAME code.shape COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/code_shape.py
                                 ${PROJECT_SOURCE_DIR} --check)
