# The ground floor every layer may use: the result type of parsers, lists of numbers as flags
# give them, statistics (one median, one interval), the names of enumerations, the UTC
# time, child processes, and independent jobs side by side (parallel.hpp, header only).
add_library(rookie_base STATIC child_process.cpp number_list.cpp statistics.cpp utc_time.cpp)
add_library(rookie::base ALIAS rookie_base)
target_include_directories(rookie_base PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rookie_base PUBLIC cxx_std_20)
target_link_libraries(rookie_base PUBLIC rookie::sanitizers PRIVATE rookie::warnings)
