# The KRK r-actions and the r-space's identity (rl/fingerprint.hpp hashes it, as it does
# the grid's and the taxi's).
add_library(rookie_ractions STATIC ractions.cpp)
add_library(rookie::ractions ALIAS rookie_ractions)
target_link_libraries(rookie_ractions PUBLIC rookie::relations PRIVATE rookie::rl rookie::warnings)
