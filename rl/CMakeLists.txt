# The ground floor of reinforcement learning in rookie: what a domain offers a learner (the
# Domain concept, rl/domain.hpp), the Q-table, and the r-space's fingerprint. Domains and
# r-actions build on it; the algorithms (learner/) build on it too, and know no domain.
add_library(rookie_rl STATIC qtable.cpp)
add_library(rookie::rl ALIAS rookie_rl)
target_include_directories(rookie_rl PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rookie_rl PUBLIC cxx_std_20)
target_link_libraries(rookie_rl PUBLIC rookie::sanitizers PRIVATE rookie::warnings)
