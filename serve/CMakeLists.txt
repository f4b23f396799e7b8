# `rookie serve`: the HTTP server over the services (cpp-httplib, Debian's libcpp-httplib-dev,
# found through its pkg-config file), the Lichess tablebase form, and the page's static files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib>=0.11)
# httplib for the benchmark's and the tests' clients too.
add_library(rookie_httplib INTERFACE)
add_library(rookie::httplib ALIAS rookie_httplib)
target_link_libraries(rookie_httplib INTERFACE PkgConfig::HTTPLIB)

add_library(rookie_serve STATIC lichess.cpp engine.cpp service.cpp static_files.cpp server.cpp)
add_library(rookie::serve ALIAS rookie_serve)
target_include_directories(rookie_serve PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rookie_serve PRIVATE
  ROOKIE_STATIC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/static")
target_link_libraries(rookie_serve PUBLIC rookie::experiments nlohmann_json::nlohmann_json
                                   PRIVATE rookie::httplib fmt::fmt rookie::warnings)
