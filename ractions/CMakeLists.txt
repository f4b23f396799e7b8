add_library(rookie_ractions STATIC ractions.cpp)
add_library(rookie::ractions ALIAS rookie_ractions)
target_link_libraries(rookie_ractions PUBLIC rookie::relations PRIVATE rookie::warnings)
