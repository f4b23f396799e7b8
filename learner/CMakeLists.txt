# The generic r-space learners (rQ-learning, Q(lambda), model-based, policy iteration), over
# the contract of rl/: they know no chess.
add_library(rookie_learner STATIC rq_learning.cpp model_learning.cpp)
add_library(rookie::learner ALIAS rookie_learner)
target_include_directories(rookie_learner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rookie_learner PUBLIC cxx_std_20)
target_link_libraries(rookie_learner PUBLIC rookie::rl rookie::sanitizers PRIVATE rookie::base rookie::warnings)
