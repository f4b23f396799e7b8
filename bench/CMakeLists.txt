# Benchmarks behind `rookie bench`, and the external-process helpers they share with the tests.
add_library(rookie_bench STATIC stockfish.cpp perft_bench.cpp tablebase_bench.cpp
  relations_bench.cpp train_bench.cpp serve_bench.cpp)
add_library(rookie::bench ALIAS rookie_bench)
target_link_libraries(rookie_bench PUBLIC rookie::board rookie::base PRIVATE rookie::tablebase rookie::store rookie::ractions rookie::krk rookie::learner rookie::experiments rookie::httplib
                                                          rookie::warnings)
