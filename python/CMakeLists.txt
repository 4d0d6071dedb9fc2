# python/: `import horde`, a pybind11 module over the compiled libraries (src/), the pure-Python
# part of the package (horde/: readers, writers, errors) and its pytest tests (tests/). Built
# for Debian's interpreter (/usr/bin/python3) when pybind11 and the Python headers are found;
# the package is assembled in build/python/horde, which PYTHONPATH=build/python imports.
set(HORDE_PYTHON "/usr/bin/python3" CACHE FILEPATH "the Python interpreter the module is built for")
if(NOT EXISTS "${HORDE_PYTHON}")
  message(STATUS "python/: ${HORDE_PYTHON} not found; the Python module is not built")
  return()
endif()
set(Python_EXECUTABLE "${HORDE_PYTHON}")
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "python/: pybind11 or the Python headers not found (apt-get install python3-pybind11 python3-dev); "
                 "the Python module is not built")
  return()
endif()

# The module is a shared object: the static libraries it links are position-independent code
# (the top-level CMakeLists.txt builds every library so, with -fno-semantic-interposition).

set(HORDE_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/horde)
file(GLOB HORDE_PYTHON_BINDINGS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(SORT HORDE_PYTHON_BINDINGS)
pybind11_add_module(_horde ${HORDE_PYTHON_BINDINGS})
target_link_libraries(_horde PRIVATE horde_app)
target_include_directories(_horde PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(_horde PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HORDE_PYTHON_PACKAGE})

# The pure-Python files, copied beside the module whenever they change.
file(GLOB HORDE_PYTHON_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/horde/*.py")
set(HORDE_PYTHON_COPIES "")
foreach(py ${HORDE_PYTHON_FILES})
  get_filename_component(name ${py} NAME)
  add_custom_command(OUTPUT ${HORDE_PYTHON_PACKAGE}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py} ${HORDE_PYTHON_PACKAGE}/${name}
    DEPENDS ${py})
  list(APPEND HORDE_PYTHON_COPIES ${HORDE_PYTHON_PACKAGE}/${name})
endforeach()
add_custom_target(horde_python ALL DEPENDS ${HORDE_PYTHON_COPIES} _horde)

# `cmake --install`: the package into the interpreter's Debian path (/usr/lib/python3/dist-packages).
execute_process(COMMAND ${HORDE_PYTHON} -c "import sysconfig; print(sysconfig.get_path('purelib', 'deb_system'))"
                OUTPUT_VARIABLE HORDE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HORDE_PYTHON_SITE)
  execute_process(COMMAND ${HORDE_PYTHON} -c "import sysconfig; print(sysconfig.get_path('purelib'))"
                  OUTPUT_VARIABLE HORDE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(HORDE_PYTHON_INSTALL_DIR "${HORDE_PYTHON_SITE}" CACHE PATH "where `cmake --install` puts the horde package")
install(TARGETS _horde LIBRARY DESTINATION ${HORDE_PYTHON_INSTALL_DIR}/horde COMPONENT python)
install(FILES ${HORDE_PYTHON_FILES} DESTINATION ${HORDE_PYTHON_INSTALL_DIR}/horde COMPONENT python)

# The pytest suite (label "python"), run by the same interpreter on the package in the build.
add_test(NAME python.pytest
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} HORDE_CLI=$<TARGET_FILE:horde>
          PYTHONDONTWRITEBYTECODE=1
          ${HORDE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 300)
