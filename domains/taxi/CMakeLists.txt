# Dietterich's taxi (Taxi-v3's rules) and its relational view: world, relations and r-actions.
add_library(rookie_taxi STATIC taxi.cpp)
add_library(rookie::taxi ALIAS rookie_taxi)
target_link_libraries(rookie_taxi PUBLIC rookie::rl fmt::fmt PRIVATE rookie::warnings)
