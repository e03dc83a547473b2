# The Python module `import railcar` (docs/python.md): pybind11 bindings of the public library
# (python/src/: include/railcar/ only, linked to railcar::railcar, nothing of the command line) and the pure-Python package (python/railcar/: the API, railcar.study on Dask).
# Built when pybind11 is found (Debian pybind11-dev / python3-pybind11); the package is
# assembled in BUILD/python/railcar, so `PYTHONPATH=BUILD/python python3 -c 'import railcar'`
# works from the build tree. Tests: python/tests/ with pytest (Debian python3-pytest), from ctest.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)   # Debian's interpreter, whose packages we use
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "railcar: pybind11 or Python 3 not found, no Python module (RAILCAR_PYTHON)")
  return()
endif()

# The module is a shared object: the static library it links (railcar_library) is built position
# independent (top-level CMakeLists.txt).
file(GLOB RAILCAR_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_railcar NO_EXTRAS ${RAILCAR_PY_SOURCES})
target_link_libraries(_railcar PRIVATE railcar::railcar)
target_include_directories(_railcar PRIVATE ${PROJECT_SOURCE_DIR}/include)   # the public API (railcar/*.h)
target_compile_options(_railcar PRIVATE -Wall -Wextra)
set(RAILCAR_PY_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/railcar)
set_target_properties(_railcar PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAILCAR_PY_PACKAGE_DIR})

# The pure-Python files next to the module, copied on every build (a change needs no reconfigure).
file(GLOB RAILCAR_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/railcar/*.py)
add_custom_target(railcar_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RAILCAR_PY_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${RAILCAR_PY_FILES} ${RAILCAR_PY_PACKAGE_DIR}
  DEPENDS ${RAILCAR_PY_FILES}
  COMMENT "railcar Python package in ${RAILCAR_PY_PACKAGE_DIR}")
add_dependencies(_railcar railcar_python_package)

# Install: the package into Debian's module directory below the prefix, on Debian's sys.path for the
# prefixes /usr and /usr/local (lib/python3.11/dist-packages).
set(RAILCAR_PY_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the railcar Python package, relative to the prefix")
install(TARGETS _railcar LIBRARY DESTINATION ${RAILCAR_PY_INSTALL_DIR}/railcar)
install(FILES ${RAILCAR_PY_FILES} DESTINATION ${RAILCAR_PY_INSTALL_DIR}/railcar)

if(BUILD_TESTING)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE RAILCAR_NO_PYTEST OUTPUT_QUIET ERROR_QUIET)
  if(RAILCAR_NO_PYTEST)
    message(STATUS "railcar: pytest not found, no Python tests")
  else()
    file(GLOB RAILCAR_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(test_file ${RAILCAR_PY_TESTS})
      get_filename_component(test_name ${test_file} NAME_WE)
      add_test(NAME python_${test_name}
        COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
        WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(python_${test_name} PROPERTIES TIMEOUT 600
        ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};RAILCAR_BINARY=$<TARGET_FILE:railcar>;RAILCAR_MODELS_DIR=${PROJECT_SOURCE_DIR}/models")
    endforeach()
  endif()
endif()
