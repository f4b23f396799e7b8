# The one place that speaks SQLite; sqlite3.h is included by the .cpp files only.
# 3.38: DROP COLUMN (3.35) and the JSON functions built in, which migration 8 -> 9 uses.
find_package(SQLite3 3.38 REQUIRED)
add_library(rookie_store STATIC database.cpp rookie_db.cpp schema.cpp tablebase_table.cpp policy_table.cpp
  sized_tablebase_table.cpp baseline_table.cpp scratch_table.cpp defender_table.cpp)
add_library(rookie::store ALIAS rookie_store)
target_include_directories(rookie_store PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(rookie_store PUBLIC cxx_std_20)
target_link_libraries(rookie_store PUBLIC rookie::sanitizers
                                   PRIVATE rookie::base SQLite::SQLite3 fmt::fmt rookie::warnings)
