add_library(rookie_tablebase STATIC tablebase.cpp retrograde.cpp graph.cpp evaluate.cpp play.cpp verify.cpp
  sized_tablebase.cpp sized_graph.cpp)
add_library(rookie::tablebase ALIAS rookie_tablebase)
find_package(Threads REQUIRED)
target_link_libraries(rookie_tablebase PUBLIC rookie::board PRIVATE Threads::Threads rookie::warnings)

# The Gaviota cross-check, a separate library so that only its users link libgaviotatb.
find_library(GAVIOTATB_LIBRARY gaviotatb REQUIRED)
find_path(GAVIOTATB_INCLUDE_DIR gtb-probe.h REQUIRED)
add_library(rookie_gaviota STATIC gaviota.cpp)
add_library(rookie::gaviota ALIAS rookie_gaviota)
target_include_directories(rookie_gaviota PRIVATE ${GAVIOTATB_INCLUDE_DIR})
target_link_libraries(rookie_gaviota PUBLIC rookie::tablebase
                                     PRIVATE ${GAVIOTATB_LIBRARY} Threads::Threads m rookie::warnings)
