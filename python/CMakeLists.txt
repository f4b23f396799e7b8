# The Python module (docs/python.md): the C++ extension rookie._rookie (pybind11) and the pure
# Python package around it, laid out in build/python/rookie/ so that PYTHONPATH=build/python
# finds it. Built for Debian's /usr/bin/python3 unless -DPython_EXECUTABLE says otherwise.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(ROOKIE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/rookie)
pybind11_add_module(rookie_python NO_EXTRAS module.cpp batch.cpp krk_batch.cpp krk_game.cpp)  # no LTO: it doubled the link time
set_target_properties(rookie_python PROPERTIES OUTPUT_NAME _rookie
                                               LIBRARY_OUTPUT_DIRECTORY ${ROOKIE_PYTHON_DIR})
target_include_directories(rookie_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rookie_python PRIVATE rookie::experiments rookie::krk rookie::grid
                                            rookie::taxi rookie::store fmt::fmt rookie::warnings)

# The package's Python files, copied next to the extension whenever they change.
set(ROOKIE_PYTHON_SOURCES __init__.py spaces.py envs.py aec.py vector.py sb3.py krk.py dqn.py bench.py)
set(copied)
foreach(name ${ROOKIE_PYTHON_SOURCES})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/rookie/${name})
  add_custom_command(OUTPUT ${ROOKIE_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${ROOKIE_PYTHON_DIR}/${name}
                     DEPENDS ${src})
  list(APPEND copied ${ROOKIE_PYTHON_DIR}/${name})
endforeach()
add_custom_target(rookie_python_files ALL DEPENDS ${copied})
add_dependencies(rookie_python rookie_python_files)

# cmake --install build --component python: the package into Python's site-packages (or
# -DROOKIE_PYTHON_INSTALL_DIR=...).
set(ROOKIE_PYTHON_INSTALL_DIR ${Python_SITEARCH} CACHE PATH "Where cmake --install puts the rookie package")
install(DIRECTORY ${ROOKIE_PYTHON_DIR} DESTINATION ${ROOKIE_PYTHON_INSTALL_DIR} COMPONENT python
        PATTERN __pycache__ EXCLUDE)

if(BUILD_TESTING)
  foreach(t envs aec tablebase evaluate dqn)
    add_test(NAME python.${t}
             COMMAND ${Python_EXECUTABLE} -m unittest -v test_${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${t} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROOKIE_BINARY=$<TARGET_FILE:rookie>;PYTHONDONTWRITEBYTECODE=1"
      LABELS python SKIP_REGULAR_EXPRESSION "skipped=")
  endforeach()
endif()
