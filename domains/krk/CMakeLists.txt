# The KRK domain: binds board, relations, r-actions and the tablebase's policy types into
# move policies and a learning domain.
add_library(rookie_krk STATIC aliasing_estimate.cpp defender.cpp front.cpp front.cpp planning_defender.cpp scratch.cpp policies.cpp diagnose.cpp domain.cpp ladder.cpp learned.cpp optimize.cpp
                              shield.cpp tables.cpp)
add_library(rookie::krk ALIAS rookie_krk)
find_package(Threads REQUIRED)
target_link_libraries(rookie_krk PUBLIC rookie::ractions rookie::tablebase rookie::rl
                                 PRIVATE Threads::Threads rookie::warnings)
