add_library(rookie_board STATIC
  square.cpp position.cpp movegen.cpp fen.cpp notation.cpp perft.cpp random_position.cpp pgn.cpp
  sized.cpp)
add_library(rookie::board ALIAS rookie_board)
target_include_directories(rookie_board PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rookie_board PUBLIC cxx_std_20)
target_link_libraries(rookie_board PUBLIC rookie::base rookie::sanitizers PRIVATE rookie::warnings)
