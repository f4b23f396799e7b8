# SVG charts and grid pictures for the reports: no chess, no learning, only drawing.
add_library(rookie_plot STATIC svg.cpp)
add_library(rookie::plot ALIAS rookie_plot)
target_include_directories(rookie_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rookie_plot PUBLIC cxx_std_20)
target_link_libraries(rookie_plot PUBLIC rookie::sanitizers PRIVATE fmt::fmt rookie::warnings)
