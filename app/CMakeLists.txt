# The command line: every command as a library (tests and fuzzers link it), and a small main.
find_package(Threads REQUIRED)

add_library(rookie_app STATIC
  cli.cpp json.cpp list_flags.cpp perft_command.cpp bench_command.cpp demo_command.cpp
  tablebase_command.cpp eval_command.cpp explain_command.cpp rspace_ablate_command.cpp rspace_command.cpp rspace_diagnose_command.cpp rspace_refine_command.cpp rspace_scratch_command.cpp selfplay_command.cpp train_self_play_command.cpp train_command.cpp policies_command.cpp
  report_command.cpp sweep_command.cpp interrupt.cpp refuse.cpp fen_input.cpp uci_command.cpp play_command.cpp
  serve_command.cpp)
add_library(rookie::app ALIAS rookie_app)
target_include_directories(rookie_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rookie_app PUBLIC rookie::play rookie::experiments rookie::board
                                        rookie::tablebase rookie::store fmt::fmt
                                        nlohmann_json::nlohmann_json Threads::Threads
                                 PRIVATE rookie::gaviota rookie::plot rookie::bench rookie::serve CLI11::CLI11
                                         rookie::warnings)

add_executable(rookie main.cpp)
target_link_libraries(rookie PRIVATE rookie::app rookie::warnings)
# The binary is build/rookie, as the README says.
set_target_properties(rookie PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
