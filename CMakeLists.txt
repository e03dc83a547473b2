cmake_minimum_required(VERSION 3.22)
project(railcar VERSION 0.1.0 LANGUAGES CXX)

# Freight-car dynamics simulator: the 27-DOF box car of the 1977 IIT/DOT report.
# Dependencies come from Debian 12 packages only (tools/install-deps.sh).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(Simbody REQUIRED)   # the Simbody engine (src/simbody/, docs/simbody.md)
# FFTW 3 (Debian libfftw3-dev): spectra and PSD (src/analysis/Spectrum.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

# ---- the model library: everything in src/ except the program's entry point
file(GLOB_RECURSE RAILCAR_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER RAILCAR_LIB_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(railcar_core STATIC ${RAILCAR_LIB_SOURCES})
target_include_directories(railcar_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(railcar_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads
  PkgConfig::FFTW3 ${Simbody_LIBRARIES})
find_package(Ceres REQUIRED)   # least squares of `railcar calibrate` (src/validation/Calibration.cpp)
target_link_libraries(railcar_core PUBLIC Ceres::ceres)
# Simbody 3.7's Xml.h uses std::iterator, deprecated in C++17.
target_compile_options(railcar_core PUBLIC -Wno-deprecated-declarations)
# Debian's Simbody 3.7 is built without NDEBUG; the inline code of its headers must match
# (with NDEBUG the State's cache bookkeeping crashes): every file that includes Simbody's
# headers (src/simbody/, tests/simbody/ only) is compiled with -UNDEBUG (docs/simbody.md).
file(GLOB_RECURSE RAILCAR_SIMBODY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/simbody/*.cpp)
set_source_files_properties(${RAILCAR_SIMBODY_SOURCES} PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
target_compile_options(railcar_core PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(railcar_core PUBLIC RAILCAR_VERSION="${PROJECT_VERSION}")
# The source tree's location reaches only the two files that look up models/ and tools/ (as a
# generated header, so that no compile command names the tree and compiler caches hit across
# checkouts).
configure_file(${PROJECT_SOURCE_DIR}/src/core/SourcePaths.h.in
  ${PROJECT_BINARY_DIR}/generated/core/SourcePaths.h @ONLY)
target_include_directories(railcar_core PRIVATE ${PROJECT_BINARY_DIR}/generated)

# ---- the command-line program
add_executable(railcar ${PROJECT_SOURCE_DIR}/src/app/main.cpp)
target_link_libraries(railcar PRIVATE railcar_core)
target_compile_options(railcar PRIVATE -Wall -Wextra)

# ---- tests (GoogleTest) and benchmarks (Google Benchmark, not run by ctest)
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
  file(GLOB RAILCAR_SIMBODY_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/simbody/*.cpp)
  set_source_files_properties(${RAILCAR_SIMBODY_TESTS} DIRECTORY tests PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
endif()

# ---- the Python module `import railcar` (python/, docs/python.md), when pybind11 is found
option(RAILCAR_PYTHON "Build the Python module (needs pybind11)" ON)
if(RAILCAR_PYTHON)
  add_subdirectory(python)
endif()
