add_executable(rookie
  main.cpp json.cpp perft_command.cpp bench_command.cpp demo_command.cpp
  tablebase_command.cpp tablebase_source.cpp eval_command.cpp strategies.cpp
  explain_command.cpp train_command.cpp policy_source.cpp small_domains.cpp report_command.cpp
  uci_engine.cpp uci_command.cpp console.cpp play_command.cpp)
target_include_directories(rookie PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rookie PRIVATE ROOKIE_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(rookie PRIVATE Threads::Threads rookie::board rookie::tablebase rookie::gaviota rookie::store rookie::krk rookie::grid rookie::taxi rookie::plot
                                     rookie::bench fmt::fmt CLI11::CLI11
                                     rookie::warnings)
# The binary is build/rookie, as the README says.
set_target_properties(rookie PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
