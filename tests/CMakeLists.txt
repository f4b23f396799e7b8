include(Catch)

# Shared test helpers: random legal positions, a naive move generator, running the binary.
add_library(rookie_testing STATIC random_positions.cpp naive_movegen.cpp run_command.cpp)
target_include_directories(rookie_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rookie_testing PUBLIC rookie::board rookie::bench PRIVATE rookie::warnings)
target_compile_definitions(rookie_testing PRIVATE ROOKIE_BINARY="$<TARGET_FILE:rookie>")

# rookie_test(name prefix [TIMEOUT seconds] sources...): one ctest per TEST_CASE, named
# prefix.<test case>, and exit code 77 (tests/skip.hpp) counts as skipped. Each case has a
# timeout: 300 s, or TIMEOUT for programs with slower cases. Measured on 2 shared cores, ctest
# -j2, the slowest case of each program took at most 110 s in Release, under ASan and (uci.*)
# under TSan, except relations' brute-force check (71 s Release, 230 s ASan: 900); cli,
# robustness and report (80-110 s) get 600.
function(rookie_test name prefix)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "TIMEOUT" "")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  if(ROOKIE_SANITIZE)
    # The brute-force checks sample their positions under the sanitizers (tests/sanitized.hpp).
    target_compile_definitions(${name} PRIVATE ROOKIE_SANITIZED=1)
  endif()
  target_link_libraries(${name} PRIVATE rookie_testing rookie::board rookie::bench
                                        Catch2::Catch2WithMain rookie::warnings)
  # --warn NoTests: a name that matches no test (a ; in it, say) fails instead of passing.
  catch_discover_tests(${name} TEST_PREFIX "${prefix}." EXTRA_ARGS --warn NoTests
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${arg_TIMEOUT})
endfunction()

rookie_test(test_board board
  test_square.cpp test_attacks.cpp test_movegen.cpp test_fen.cpp test_notation.cpp
  test_perft.cpp test_index.cpp test_sized.cpp)
rookie_test(test_oracles oracle test_stockfish.cpp)
rookie_test(test_tablebase tablebase test_tablebase.cpp test_evaluate.cpp test_sized_tablebase.cpp)
target_link_libraries(test_tablebase PRIVATE rookie::tablebase rookie::gaviota)
target_compile_definitions(test_tablebase PRIVATE ROOKIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rookie_test(test_relations relations TIMEOUT 900 test_relations.cpp test_ractions.cpp
  test_sized_relations.cpp)
target_link_libraries(test_relations PRIVATE rookie::krk)
rookie_test(test_learner learner test_learner.cpp)
target_link_libraries(test_learner PRIVATE rookie::krk rookie::learner)
rookie_test(test_shield shield test_shield.cpp)
target_link_libraries(test_shield PRIVATE rookie::krk rookie::learner)
rookie_test(test_uci uci test_uci.cpp)
target_link_libraries(test_uci PRIVATE rookie::tablebase)
target_compile_definitions(test_uci PRIVATE ROOKIE_BINARY_PATH="$<TARGET_FILE:rookie>")
add_dependencies(test_uci rookie)
rookie_test(test_store store test_store.cpp)
target_link_libraries(test_store PRIVATE rookie::store rookie::tablebase)
rookie_test(test_cli cli TIMEOUT 600 test_cli.cpp)
add_dependencies(test_cli rookie)
target_compile_definitions(test_cli PRIVATE ROOKIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rookie_test(test_robustness robustness TIMEOUT 600 test_robustness.cpp)
target_link_libraries(test_robustness PRIVATE rookie::store rookie::tablebase)
target_compile_definitions(test_robustness PRIVATE ROOKIE_BINARY_PATH="$<TARGET_FILE:rookie>"
                                                   ROOKIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_robustness rookie)
rookie_test(test_domains domains test_domains.cpp)
target_link_libraries(test_domains PRIVATE rookie::grid rookie::taxi rookie::learner)
target_compile_definitions(test_domains PRIVATE ROOKIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_domains rookie)
rookie_test(test_plot plot test_plot.cpp)
target_link_libraries(test_plot PRIVATE rookie::plot)
rookie_test(test_report report TIMEOUT 600 test_report.cpp)
add_dependencies(test_report rookie)
target_link_libraries(test_report PRIVATE rookie::store)
rookie_test(test_experiments experiments test_experiments.cpp)
target_link_libraries(test_experiments PRIVATE rookie::experiments rookie::store)
rookie_test(test_services services test_services.cpp)
target_link_libraries(test_services PRIVATE rookie::experiments rookie::store)
rookie_test(test_probe_service probe_service test_probe_service.cpp)
target_link_libraries(test_probe_service PRIVATE rookie::experiments rookie::store)
rookie_test(test_demo_sweep demo_sweep test_demo_sweep.cpp)
target_link_libraries(test_demo_sweep PRIVATE rookie::experiments rookie::store)

# The command layer's shape (issue 26): no function in app/ or experiments/ over 60 lines, no
# app/*_command.cpp over 150 lines, app/ at most 3,000 lines. The script says what is over.
add_test(NAME code.shape COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/code_shape.py
                                 ${PROJECT_SOURCE_DIR} --check)
