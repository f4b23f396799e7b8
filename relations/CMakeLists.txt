add_library(rookie_relations STATIC advice.cpp pool.cpp relations.cpp)
add_library(rookie::relations ALIAS rookie_relations)
target_link_libraries(rookie_relations PUBLIC rookie::board PRIVATE rookie::warnings)
