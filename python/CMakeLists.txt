# python/: the pybind11 module `dynlab` (build/python/dynlab*.so; `import dynlab` with
# PYTHONPATH=build/python). Built only when Debian's pybind11-dev and python3-dev are found.
#
# The interpreter is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise: its
# python3-numpy and pybind11-dev match it, whereas a `python3` earlier on PATH (pyenv, a venv) may
# be another version without NumPy.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT TARGET dynlab_cli)  # display() prints through tools' toolbox format
  message(STATUS "python: the tools room is not built; the dynlab Python module is skipped")
  return()
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "python: pybind11-dev or python3-dev not found; the dynlab Python module is skipped")
  return()
endif()

# NO_EXTRAS: no link-time optimisation (its serial LTRANS warning, and minutes on 2 cores).
pybind11_add_module(dynlab_python MODULE NO_EXTRAS src/module.cpp src/robot_handle.cpp src/joint_arrays.cpp)
target_link_libraries(dynlab_python PRIVATE dynlab_dynamics dynlab_cli dynlab_warnings)
set_target_properties(dynlab_python PROPERTIES OUTPUT_NAME dynlab
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# <prefix>/lib/python3/dist-packages, where Debian's python3 looks (not the multiarch LIBDIR).
set(DYNLAB_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python module is installed, relative to the prefix")
install(TARGETS dynlab_python LIBRARY DESTINATION ${DYNLAB_PYTHON_INSTALL_DIR} COMPONENT python)

if(DYNLAB_TESTS)
  set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME "python: the lecture's session numbers"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/lecture_test.py)
  add_test(NAME "python: examples/lecture14.py replays the session"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/example_test.py
                   ${PROJECT_SOURCE_DIR}/examples/lecture14.py)
  set_tests_properties("python: the lecture's session numbers" "python: examples/lecture14.py replays the session"
                       PROPERTIES ENVIRONMENT "${python_env}")
  # The same numbers with the module imported from an installed prefix (cmake --install).
  add_test(NAME "python: the lecture's session numbers from an installed prefix"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed_test.py ${CMAKE_COMMAND}
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/installed-prefix)
endif()
