cmake_minimum_required(VERSION 3.25)
project(rookie VERSION 0.1.0 DESCRIPTION "KRK endgame engine and relational reinforcement learner"
        LANGUAGES CXX)

# Everything is configured per target; see cmake/ for the warning and sanitizer interfaces.
option(ROOKIE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ROOKIE_WERROR "Treat warnings as errors" OFF)
option(ROOKIE_PYTHON "Build the Python module in python/ (pybind11)" ON)
if(ROOKIE_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries go into the module too
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, which sees python3-numpy and torch
  endif()
endif()

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

find_package(fmt 9 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_subdirectory(base)
add_subdirectory(board)
add_subdirectory(tablebase)
add_subdirectory(store)
add_subdirectory(rl)
add_subdirectory(relations)
add_subdirectory(ractions)
add_subdirectory(plot)
add_subdirectory(learner)
add_subdirectory(domains/krk)
add_subdirectory(domains/grid)
add_subdirectory(domains/taxi)
add_subdirectory(bench)
add_subdirectory(experiments)
add_subdirectory(serve)
add_subdirectory(play)
add_subdirectory(app)

# The libraries of many translation units compiled as a few unity files: make test sets it for the
# sanitizer builds (in Release these four took 220 s of CPU as unity files, 367 s file by file);
# the Release build stays per file, so that it still catches a missing include or a clash
# between two files' names.
option(ROOKIE_UNITY "Unity-build experiments/, app/, serve/ and bench/" OFF)
if(ROOKIE_UNITY)
  set_target_properties(rookie_experiments rookie_app rookie_serve rookie_bench
                        PROPERTIES UNITY_BUILD ON)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
if(ROOKIE_PYTHON)
  add_subdirectory(python)
endif()

# libFuzzer harnesses (make fuzz): configure with clang, -DROOKIE_FUZZ=ON -DROOKIE_SANITIZE=ON.
option(ROOKIE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
if(ROOKIE_FUZZ)
  add_subdirectory(fuzz)
endif()
