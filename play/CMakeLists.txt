find_package(Threads REQUIRED)
# play/: the UCI engine and the human console, over the experiments layer: the protocols that
# `rookie uci` and `rookie play` speak, on their own so that the UCI and console fuzzers (and
# `make fuzz`) do not build every command.
add_library(rookie_play STATIC uci_engine.cpp console.cpp version.cpp)
add_library(rookie::play ALIAS rookie_play)
target_include_directories(rookie_play PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rookie_play PRIVATE ROOKIE_VERSION="${PROJECT_VERSION}")
target_link_libraries(rookie_play PUBLIC rookie::experiments rookie::board rookie::tablebase
                                         rookie::store fmt::fmt Threads::Threads
                                  PRIVATE rookie::warnings)

