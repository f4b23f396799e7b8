# The grid world of the paper's section 4: world, relations and r-actions.
add_library(rookie_grid STATIC grid.cpp)
add_library(rookie::grid ALIAS rookie_grid)
target_link_libraries(rookie_grid PUBLIC rookie::rl fmt::fmt PRIVATE rookie::warnings)
